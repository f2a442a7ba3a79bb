#!/usr/bin/env bash
# Runs drills and prints a markdown table of their results (docs/DRILLS.md).
#   results_table.sh GROUND_WORLD HOSTS DDS DRILL.yaml...
# Each drill runs once with --json; the table has one row per drill.
set -euo pipefail
gw="$1" hosts="$2" dds="$3"; shift 3
work="$(mktemp -d /tmp/hexswarm-drill-table.XXXXXX)"
trap 'rm -rf "$work"' EXIT
for drill in "$@"; do
  name="$(basename "$drill" .yaml)"
  "$gw" drill "$drill" --hosts "$hosts" --dds "$dds" --json > "$work/$name.json" 2> "$work/$name.err" || true
done
python3 - "$work" "$hosts" "$dds" "$@" <<'PY'
import json, os, sys
work, hosts, dds, drills = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
print("| drill | hosts | dds | done | map_delta lost | intent lost | recovery after heal (ms) | exploration (steps / re-explored; baseline) |")
print("|---|---|---|---|---|---|---|---|")
for d in drills:
    name = os.path.basename(d)[:-5]
    try:
        r = json.load(open(os.path.join(work, name + ".json")))
    except Exception:
        print("| %s | %s | %s | ERROR: %s | | | | |" % (name, hosts, dds, open(os.path.join(work, name + ".err")).read().strip()[:80]))
        continue
    m = r["messages"]
    rec = ", ".join("%s %s%s" % (f["kind"], f["recovery_ms"] if f["recovered"] else "NOT",
                                 " (resumed from step %d)" % f["resumed_from_step"] if f.get("resumed_from_step") is not None else "")
                    for f in r["faults"] if f["until_s"] is not None) or "-"
    e = r.get("exploration")
    ex = "-" if not e else "%s %s / %s; %s / %s" % ("finished" if e["finished"] else "NOT finished", e["steps"], e["redundant_visits"], e["baseline"]["steps"], e["baseline"]["redundant_visits"])
    ok = "yes" if r["completed"] and not r["error"] else "NO: " + r["error"][:60]
    print("| %s | %s | %s | %s | %.2f%% | %.2f%% | %s | %s |" % (name, hosts, dds, ok, m["map_delta"]["lost_percent"], m["intent"]["lost_percent"], rec, ex))
PY
