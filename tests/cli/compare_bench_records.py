#!/usr/bin/env python3
"""Two bench campaign folders hold the same records, wall times aside.

usage: compare_bench_records.py FOLDER_A FOLDER_B  (exit 0: identical)"""
import json
import sys


def timeless(path):
    with open(path + "/runs.json") as f:
        records = json.load(f)
    for r in records:
        r["run"].pop("wall_time_s")
        r["run"].pop("cpu_time_s")
        for h in r["run"]["history"]:
            del h[2:]
    return records


a, b = timeless(sys.argv[1]), timeless(sys.argv[2])
if not a:
    sys.exit("no records in " + sys.argv[1])
if a != b:
    for x, y in zip(a, b):
        if x != y:
            sys.exit("records differ: %s vs %s" % (x["id"], y["id"]))
    sys.exit("record counts differ: %d vs %d" % (len(a), len(b)))
print("identical: %d records" % len(a))
