"""Every shipped scene (input/*.yaml, input/stress/*.yaml) loads, generates
its particles and takes its first steps on 2 ranks with status ok, nothing
lost: no scene rots unnoticed (the 3D ones coarsened), and summary.json
records the snapshot bytes written and the time the writes took; every
key a scene sets is read, and one that is not (it does not apply to the
entry's type or motion) is named in a warning."""
import glob, os, sys
from mpsrun import ROOT, run, check

ok = True
scenes = sorted(glob.glob(os.path.join(ROOT, "input", "*.yaml")) + glob.glob(os.path.join(ROOT, "input", "stress", "*.yaml")))
for path in scenes:
    rel = os.path.relpath(path, ROOT)
    name = rel.replace("/", "_")[:-5]
    out = os.path.abspath(f"phys_scene_{name}")
    opts = ["-end_time", 0.003, "-output_interval", 0.003]
    if "3d" in name:  # the 3D scenes are sized for real runs
        opts += ["-spacing", 0.04 if "obstacle" in name else 0.03]
    s = run(rel, out, 2, *opts)
    print(f"{rel}: {s['particles']} particles, {s['steps']} steps, status {s['status']}")
    ok &= check(s["status"] == "ok" and s["particles_final"] == s["particles"] and s["steps"] >= 1, f"{rel}: first steps")
    ok &= check("is not used here" not in s["_stderr"], f"{rel}: every key it sets is read")
    # two snapshots (t = 0 and the end) of 80 bytes per particle, with their write time
    ok &= check(s["snapshot_bytes"] == 2 * 80 * s["particles"] and s["snapshot_write_s"] > 0, f"{rel}: snapshot bytes and time recorded")
ok &= check(len(scenes) >= 20, f"{len(scenes)} scenes found")
# a key the scene's choices do not read (a still wall's amplitude) runs, with a warning that names it
s = run("input/dam_break_2d.yaml", os.path.abspath("phys_scene_unused_key"), 1, "-end_time", 0.003, "-walls_0_amplitude", 0.1)
ok &= check("key 'walls_0_amplitude' is not used here" in s["_stderr"] and "'0.1' is ignored" in s["_stderr"], "an unused key: warned")
# the file's polygon vertices, left unread when the command line makes the wall a box
s = run("input/launching_2d.yaml", os.path.abspath("phys_scene_unused_file_key"), 1, "-end_time", 0.002,
        "-walls_1_type", "box", "-walls_1_min", "0,0", "-walls_1_max", "0.3,0.05")
ok &= check("key 'walls_1_vertices' is not used here" in s["_stderr"], "a file's key the command line's choice leaves unread: warned")
# a key set in the file and on the command line, and read by neither (a front probe has no position)
text = open(os.path.join(ROOT, "input/dam_break_2d.yaml")).read().replace("{name: front, type: front, axis: 0}",
                                                                         "{name: front, type: front, axis: 0, at: [0.1]}")
assert "at: [0.1]" in text
both = os.path.abspath("phys_scene_unused_key_twice.yaml")
open(both, "w").write(text)
s = run(both, os.path.abspath("phys_scene_unused_key_twice"), 1, "-end_time", 0.003, "-probes_0_at", "0.2")
ok &= check("key 'probes_0_at' is not used here" in s["_stderr"], "a key in the file and on the command line, unread: warned")
sys.exit(0 if ok else 1)
