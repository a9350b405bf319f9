#!/bin/sh
# Runs a command as on a full disk: the file-size limit is 0 bytes, so every
# write to a regular file fails (EFBIG); SIGXFSZ is ignored so that the write
# returns that error instead of killing the program. Unlike a read-only
# folder this also holds for root (the tests may run as root).
trap '' XFSZ
ulimit -f 0
exec "$@"
