# Run by Blender (`blender -b --factory-startup --python compare_import.py -- OUT.bvh OUT.csv`):
# imports OUT.bvh with Blender's own BVH importer and compares every bone's head, frame by frame,
# with OUT.csv, the positions our reader gives for the same file (`inbetween export --csv`).
# Exits 1 when the mean or the largest distance is above the limit (file units; 0.5 cm for cm
# files). Not for: anything but this check.
import builtins
import csv
import math
import sys

import bpy

# Debian's Blender 3.4 importer opens files with mode 'rU', which its Python 3.11 no longer
# accepts; read it as 'r' (the same thing since Python 3) so Blender's own importer runs.
_open = builtins.open
builtins.open = lambda file, mode="r", *a, **k: _open(file, mode.replace("U", ""), *a, **k)

LIMIT = 0.5  # file units (cm for the files this test exports)

args = sys.argv[sys.argv.index("--") + 1:]
bvh_path, csv_path = args[0], args[1]
limit = float(args[2]) if len(args) > 2 else LIMIT

bpy.ops.import_anim.bvh(filepath=bvh_path, global_scale=1.0, frame_start=1, use_fps_scale=False,
                        update_scene_fps=False, update_scene_duration=True, rotate_mode='NATIVE',
                        axis_forward='-Z', axis_up='Y')
builtins.open = _open
armature = bpy.context.object
scene = bpy.context.scene

with open(csv_path, newline="") as f:
    rows = list(csv.reader(f))
header = rows[0]
joints = [header[i][:-2] for i in range(1, len(header), 3)]
bones = armature.pose.bones
compared = [(j, name) for j, name in enumerate(joints) if name in bones]
if len(compared) < 2:
    print("blender check: fewer than 2 joints of the CSV are bones of the import", file=sys.stderr)
    sys.exit(1)

total, count, worst, worst_at = 0.0, 0, 0.0, ""
for row in rows[1:]:
    i = int(row[0])  # frame of the BVH file, 0-based; Blender's import starts at frame 1
    scene.frame_set(1 + i)
    for j, name in compared:
        head = armature.matrix_world @ bones[name].head
        # Blender is Z up with the BVH's -Z as its forward +Y: BVH (x, y, z) = (x, z, -y).
        ours = [float(v) for v in row[1 + 3 * j: 4 + 3 * j]]
        d = math.dist((head.x, head.z, -head.y), ours)
        total += d
        count += 1
        if d > worst:
            worst, worst_at = d, "%s at frame %d" % (name, i)

mean = total / count
print("blender check: %d frames x %d joints, mean %.4f, max %.4f (%s), limit %.3g file units"
      % (len(rows) - 1, len(compared), mean, worst, worst_at, limit))
sys.exit(0 if worst <= limit else 1)
