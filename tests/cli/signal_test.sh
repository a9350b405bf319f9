#!/usr/bin/env bash
# A signal to a running study: the study ends with the expected exit code and
# no forked Ipopt worker survives it. No wall-time assertion: the waits are
# only generous upper bounds for a loaded machine.
#   signal_test.sh LANDER_GAIT STUDY WORKDIR "SIGNALS" EXPECTED_CODE
# SIGNALS is one or more signal names sent back to back ("TERM", "KILL", "INT INT").
set -u
lg=$1 study=$2 dir=$3 signals=$4 expected=$5
rm -rf "$dir" && mkdir -p "$dir"
"$lg" study "$study" -o "$dir/results" > "$dir/out.txt" 2>&1 &
pid=$!
kids=""
for _ in $(seq 1 1200); do  # up to 2 min for the workers to start
  kids=$(pgrep -P "$pid" | tr '\n' ' ')
  [ -n "$kids" ] && grep -q "start ipopt" "$dir/out.txt" && break
  kill -0 "$pid" 2> /dev/null || break
  sleep 0.1
done
if [ -z "$kids" ]; then
  echo "FAIL: no worker process started"; cat "$dir/out.txt"; kill -9 "$pid" 2> /dev/null; exit 1
fi
for s in $signals; do kill "-$s" "$pid"; done
for _ in $(seq 1 1200); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
if kill -0 "$pid" 2> /dev/null; then
  echo "FAIL: the study still runs after SIG$signals"; kill -9 "$pid"; exit 1
fi
wait "$pid"
code=$?
alive() {  # a zombie waiting for init to reap it counts as gone
  local state
  state=$(awk '{print $3}' "/proc/$1/stat" 2> /dev/null) || return 1
  [ -n "$state" ] && [ "$state" != Z ]
}
survivors=""
for _ in $(seq 1 300); do
  survivors=""
  for k in $kids; do alive "$k" && survivors="$survivors $k"; done
  [ -z "$survivors" ] && break
  sleep 0.1
done
if [ -n "$survivors" ]; then
  echo "FAIL: workers survived SIG$signals:$survivors"; ps -o pid,ppid,etime,cmd -p "${survivors# }"; kill -9 $survivors; exit 1
fi
if [ "$code" != "$expected" ]; then
  echo "FAIL: exit code $code after SIG$signals, expected $expected"; cat "$dir/out.txt"; exit 1
fi
echo "ok: SIG$signals, exit code $code, workers ($kids) gone"
