"""Runs inside Blender (blender -b --factory-startup --python blender_import.py -- DIR OUT.json):
imports every animated file listed in DIR/index.json with Blender's own glTF importer and records
what Blender made of it: the armature's bones, the `holostep` action's frame range, and the
pelvis bone's world position at the last frame. run_blender_check.py judges the record."""
import json
import os
import sys

import numpy
if not hasattr(numpy, "bool"):  # Debian 12's Blender 3.4 importer still uses np.bool
    numpy.bool = bool
import bpy  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:]
folder, out_path = args[0], args[1]
records = []
for side_file in json.load(open(os.path.join(folder, "index.json"))):
    side = json.load(open(os.path.join(folder, side_file)))
    rec = {"name": side["name"], "error": None}
    try:
        bpy.ops.wm.read_factory_settings(use_empty=True)
        bpy.ops.import_scene.gltf(filepath=os.path.join(folder, side["file"]))
        arms = [o for o in bpy.data.objects if o.type == "ARMATURE"]
        rec["armatures"] = len(arms)
        arm = arms[0]
        rec["bones"] = [b.name for b in arm.data.bones]
        actions = [a for a in bpy.data.actions if a.name.startswith(side["animation"])]
        rec["actions"] = [a.name for a in bpy.data.actions]
        act = actions[0]
        rec["frame_range"] = list(act.frame_range)
        scene = bpy.context.scene
        rec["fps"] = scene.render.fps / scene.render.fps_base
        ad = arm.animation_data or arm.animation_data_create()
        for track in ad.nla_tracks:
            track.mute = True
        ad.action = act
        frame = act.frame_range[1]
        scene.frame_set(int(round(frame)))
        heads = {pb.name: list(arm.matrix_world @ pb.head) for pb in arm.pose.bones}
        rec["heads_at_end"] = heads
    except Exception as e:  # recorded, judged outside
        rec["error"] = f"{type(e).__name__}: {e}"
    records.append(rec)
with open(out_path, "w") as f:
    json.dump(records, f)
