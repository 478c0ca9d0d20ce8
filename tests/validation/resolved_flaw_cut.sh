#!/bin/bash
# The flaw cut on a resolved flaw: a half-size specimen (38.1 x 76.2 mm, the same 12.7 x 1.3 mm
# flaw at 45 deg) at 0.3 mm spacing, 4.3 particles across the aperture, run past its peak
# with the cut on reference positions (the default) and with no cut. Writes
# tests/validation/results/resolved_flaw_cut.json. About 25 minutes per run on one core.
# Usage: resolved_flaw_cut.sh SPHFRAC WORK_DIR
set -eu
sphfrac=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
for cut in reference none; do
  "$sphfrac" run "$here/../../cases/wong_flaw_45.toml" -o "$work/$cut" --force --no-plots \
    --set specimen.width_m=0.0381 --set specimen.height_m=0.0762 --set specimen.particle_spacing_m=0.3e-3 \
    --set sph.flaw_cut=\"$cut\" --set run.target_axial_strain=0.006 --set output.history_every_steps=50
done
/usr/bin/python3 - "$work" "$here/results/resolved_flaw_cut.json" <<'PY'
import filecmp, json, os, sys
work, out = sys.argv[1:3]
result = {"histories_identical": filecmp.cmp(os.path.join(work, "reference", "history.csv"),
                                             os.path.join(work, "none", "history.csv"), shallow=False)}
for cut in ("reference", "none"):
    with open(os.path.join(work, cut, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(work, cut, "cracks.json")) as f:
        first = json.load(f)["cracks"][:2]
    result[cut] = {k: s[k] for k in ("solid_particles", "steps", "wall_s", "peak_axial_stress_Pa", "strain_at_peak",
                                     "cracks")}
    result[cut]["first_cracks"] = first
with open(out, "w") as f:
    json.dump(result, f, indent=1)
print(json.dumps({k: result[k] for k in ("histories_identical",)}))
PY
