# World positions of every BVH joint on every frame, as Blender computes them.
#
#   blender -b --factory-startup --python-exit-code 1 -P blender_positions.py -- IN.bvh OUT.csv [--every K]
#
# Imports IN.bvh with Blender's own importer (io_anim_bvh) and writes
# `frame,joint,x,y,z` (frames from 0, as in the file; with --every K only
# frames 0, K, 2K, ...). Exits non-zero if the importer reports any error or
# warning, does not return FINISHED, or the animation does not have the
# file's frame count.
#
# Import options, from io_anim_bvh/__init__.py and import_bvh.py (3.4):
# - axis_forward='Y', axis_up='Z': axis_conversion() returns the identity when
#   the source axes equal its targets (to_forward='Y', to_up='Z'), so the
#   armature keeps the file's coordinates (the default, -Z/Y, turns Y-up into
#   Z-up);
# - global_scale=1; rotate_mode='NATIVE': each pose bone gets the Euler order
#   of its CHANNELS line;
# - frame_start=1 (the importer clamps lower values to 1), use_fps_scale off:
#   file frame i is keyed on scene frame i + 1, linear interpolation.
#
# Joint positions in Blender's model: one bone per BVH joint (End Sites are
# not bones). A bone's head is its joint's position: rest heads are the
# accumulated OFFSETs, and position channels replace the OFFSET (pose location
# = bvh_loc - rest_head_local). A bone's tail is not a joint: it is the End
# Site, the single child's head, the mean of several children's heads, or a
# made-up point when that would give a zero-length bone (Bandai's End Sites
# are 0 0 0). So we write the heads, in world space: matrix_world @ head.
import sys

import bpy
import io_anim_bvh.import_bvh as import_bvh

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
every = 1
if "--every" in argv:
    i = argv.index("--every")
    every = int(argv[i + 1])
    del argv[i:i + 2]
if len(argv) != 2 or every < 1:
    sys.exit("usage: blender -b --factory-startup --python-exit-code 1 -P blender_positions.py -- "
             "IN.bvh OUT.csv [--every K]")
bvh_path, csv_path = argv

# Debian's Blender 3.4.1 opens the file with mode 'rU', which Python 3.11
# rejects: give the importer an open() without the 'U'.
_open = open


def open_without_u(file, mode="r", *args, **kwargs):
    return _open(file, mode.replace("U", ""), *args, **kwargs)


import_bvh.open = open_without_u

# Every report the importer makes goes through the `report` it is given
# (self.report of the operator): record them.
reports = []
_load = import_bvh.load


def load_recording_reports(context, filepath, *, report=print, **kwargs):
    def recording_report(kinds, message):
        reports.append((set(kinds), message))
        return report(kinds, message)
    return _load(context, filepath, report=recording_report, **kwargs)


import_bvh.load = load_recording_reports


def fail(message):
    print(f"blender_positions.py: error: {bvh_path}: {message}", file=sys.stderr)
    sys.exit(1)


def file_frame_count(path):
    with _open(path, "rb") as f:
        for line in f:
            words = line.split()
            if len(words) == 2 and words[0].lower() == b"frames:":
                return int(words[1])
    fail("no 'Frames:' line")


try:
    result = bpy.ops.import_anim.bvh(
        filepath=bvh_path, target='ARMATURE', global_scale=1.0, frame_start=1,
        use_fps_scale=False, update_scene_fps=False, update_scene_duration=False,
        use_cyclic=False, rotate_mode='NATIVE', axis_forward='Y', axis_up='Z')
except Exception as e:  # an exception in the importer: the operator raises RuntimeError
    fail(f"import failed: {e}")
bad = [(kinds, message) for kinds, message in reports
       if kinds & {'ERROR', 'ERROR_INVALID_INPUT', 'ERROR_INVALID_CONTEXT', 'ERROR_OUT_OF_MEMORY', 'WARNING'}]
for kinds, message in bad:
    print(f"blender_positions.py: {bvh_path}: importer {'/'.join(sorted(kinds))}: {message}", file=sys.stderr)
if bad:
    fail(f"{len(bad)} error/warning report(s) from the importer")
if result != {'FINISHED'}:
    fail(f"the importer returned {result}, not FINISHED")

armatures = [o for o in bpy.context.scene.objects if o.type == 'ARMATURE']
if len(armatures) != 1:
    fail(f"expected one armature, found {len(armatures)}")
arm = armatures[0]
if arm.matrix_world != arm.matrix_world.Identity(4):
    fail(f"the armature's world matrix is not the identity: {arm.matrix_world}")

frames = file_frame_count(bvh_path)
action = arm.animation_data.action if arm.animation_data else None
keyed = 0
if action and action.fcurves:
    keyed = max(len(c.keyframe_points) for c in action.fcurves)
if frames > 0 and keyed != frames:
    fail(f"the file says {frames} frames, Blender keyed {keyed}")

scene = bpy.context.scene
bones = list(arm.pose.bones)
with _open(csv_path, "w", newline="\n") as out:
    out.write("frame,joint,x,y,z\n")
    for frame in range(0, frames, every):
        scene.frame_set(frame + 1)
        m = arm.matrix_world
        for bone in bones:
            p = m @ bone.head
            out.write(f"{frame},{bone.name},{p.x:.9g},{p.y:.9g},{p.z:.9g}\n")
print(f"blender_positions.py: {bvh_path}: {len(bones)} bones, {frames} frames, "
      f"{len(range(0, frames, every))} written")
