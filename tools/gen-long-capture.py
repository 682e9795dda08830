#!/usr/bin/env python3
"""Writes a long constructed BVH capture: a walk along +X at a steady speed, for measuring how
stepgraph handles long captures (docs/performance.md, "Long captures"). Never commit its output.

    tools/gen-long-capture.py OUT.bvh --minutes 120 --rate 240 --joints 100 [--speed 1.4]
    tools/gen-long-capture.py OUT.bvh --minutes 20 --rate 120 --joints 38 --manifest

The skeleton has CMU-style names (Hips, LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase, ...), so
that stepgraph finds its feet, padded with finger chains to exactly --joints joints, end sites
included (stepgraph counts them, as the limits do). The root has 6 channels, every other joint
3 rotation channels; values are written in centimetres and degrees with 4 decimals, as exporters
commonly write them. The legs swing through a periodic gait cycle (the rotations repeat every
cycle, so each distinct line is formatted once) while the root moves on: after 2 hours at
1.4 m/s it is 10 km from the origin, the case that decides how the root must be stored.

--manifest also writes MANIFEST.tsv beside OUT.bvh (one take, action walk) for `analyze`.
Python 3 only, no third-party module.
"""

import argparse
import math
import os
import sys

CORE = [
    # (name, parent, offset in cm)
    ("Hips", None, (0.0, 95.0, 0.0)),
    ("LeftUpLeg", "Hips", (9.0, -5.0, 0.0)),
    ("LeftLeg", "LeftUpLeg", (0.0, -42.0, 0.0)),
    ("LeftFoot", "LeftLeg", (0.0, -42.0, 0.0)),
    ("LeftToeBase", "LeftFoot", (0.0, -6.0, 13.0)),
    ("RightUpLeg", "Hips", (-9.0, -5.0, 0.0)),
    ("RightLeg", "RightUpLeg", (0.0, -42.0, 0.0)),
    ("RightFoot", "RightLeg", (0.0, -42.0, 0.0)),
    ("RightToeBase", "RightFoot", (0.0, -6.0, 13.0)),
    ("Spine", "Hips", (0.0, 10.0, 0.0)),
    ("Spine1", "Spine", (0.0, 15.0, 0.0)),
    ("Neck", "Spine1", (0.0, 20.0, 0.0)),
    ("Head", "Neck", (0.0, 10.0, 0.0)),
    ("LeftShoulder", "Spine1", (4.0, 17.0, 0.0)),
    ("LeftArm", "LeftShoulder", (14.0, 0.0, 0.0)),
    ("LeftForeArm", "LeftArm", (28.0, 0.0, 0.0)),
    ("LeftHand", "LeftForeArm", (25.0, 0.0, 0.0)),
    ("RightShoulder", "Spine1", (-4.0, 17.0, 0.0)),
    ("RightArm", "RightShoulder", (-14.0, 0.0, 0.0)),
    ("RightForeArm", "RightArm", (-28.0, 0.0, 0.0)),
    ("RightHand", "RightForeArm", (-25.0, 0.0, 0.0)),
]
# End sites of the core chains (counted as joints).
CORE_ENDS = ["LeftToeBase", "RightToeBase", "Head"]


def build_skeleton(total):
    """Joints as (name, parent, offset, has_channels), parents first, `total` in all."""
    joints = [(n, p, o, True) for n, p, o in CORE]
    ends = list(CORE_ENDS)
    hands = ["LeftHand", "RightHand"]
    # Finger chains of up to 3 joints and an end site, alternating hands, until the count fits.
    finger = 0
    while len(joints) + len(ends) + len(hands) < total:
        room = total - (len(joints) + len(ends) + len(hands))
        hand = hands[finger % 2]
        side = 1.0 if hand.startswith("Left") else -1.0
        parent = hand
        length = min(3, room - 1) if room > 1 else 0
        if length <= 0:
            break
        for k in range(length):
            name = f"{hand}Finger{finger // 2 + 1}_{k + 1}"
            joints.append((name, parent, (side * 3.0, 0.0, 1.0 * (finger // 2 - 2)), True))
            parent = name
        ends.append(parent)
        finger += 1
    ends += hands[: max(0, total - len(joints) - len(ends))]
    if len(joints) + len(ends) != total:
        raise SystemExit(f"cannot build a skeleton of exactly {total} joints (try another count)")
    return joints, set(ends)


def hierarchy_text(joints, ends):
    children = {}
    for name, parent, _, _ in joints:
        children.setdefault(parent, []).append(name)
    offsets = {name: off for name, _, off, _ in joints}
    lines = ["HIERARCHY"]

    def emit(name, depth):
        pad = "  " * depth
        kind = "ROOT" if depth == 0 else "JOINT"
        lines.append(f"{pad}{kind} {name}")
        lines.append(f"{pad}{{")
        x, y, z = offsets[name]
        lines.append(f"{pad}  OFFSET {x:.4f} {y:.4f} {z:.4f}")
        if depth == 0:
            lines.append(f"{pad}  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation")
        else:
            lines.append(f"{pad}  CHANNELS 3 Zrotation Yrotation Xrotation")
        for child in children.get(name, []):
            emit(child, depth + 1)
        if name in ends:
            lines.append(f"{pad}  End Site")
            lines.append(f"{pad}  {{")
            lines.append(f"{pad}    OFFSET 0.0000 -3.0000 0.0000")
            lines.append(f"{pad}  }}")
        lines.append(f"{pad}}}")

    emit(joints[0][0], 0)
    return "\n".join(lines) + "\n"


def pose_angles(name, phase, amplitude=1.0):
    """(z, y, x) degrees of a joint at gait phase 0..1: legs and arms swing, the rest sways."""
    s = amplitude * math.sin(2 * math.pi * phase)
    c = amplitude * math.cos(2 * math.pi * phase)
    left = name.startswith("Left")
    sign = 1.0 if left else -1.0
    if name.endswith("UpLeg"):
        return (0.0, 0.0, -25.0 * sign * s)
    if name.endswith("Leg"):
        # The knee bends in the swing half of its own leg's cycle only.
        swing = max(0.0, -sign * s)
        return (0.0, 0.0, 55.0 * swing)
    if name.endswith("Foot"):
        return (0.0, 0.0, 10.0 * sign * c)
    if name.endswith("Arm") and "Fore" not in name:
        return (sign * 70.0, 0.0, 20.0 * sign * s)
    if name.startswith("Spine"):
        return (2.0 * s, 3.0 * c, 0.0)
    if "Finger" in name:
        return (0.0, 0.0, 10.0 + 5.0 * c)
    return (0.0, 0.0, 0.0)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--minutes", type=float, required=True)
    ap.add_argument("--rate", type=float, default=120.0, help="frames per second")
    ap.add_argument("--joints", type=int, default=38, help="joints, end sites included")
    ap.add_argument("--speed", type=float, default=1.4, help="walking speed, m/s")
    ap.add_argument("--cycle", type=float, default=1.1, help="gait cycle (two steps), s")
    ap.add_argument("--stop", type=float, default=5.0, help="standing still at the end, s")
    ap.add_argument("--manifest", action="store_true", help="write MANIFEST.tsv beside OUT")
    args = ap.parse_args(argv)
    if args.joints < len(CORE) + len(CORE_ENDS):
        raise SystemExit(f"--joints must be at least {len(CORE) + len(CORE_ENDS)}")
    joints, ends = build_skeleton(args.joints)
    frames = int(round(args.minutes * 60.0 * args.rate)) + 1
    dt = 1.0 / args.rate
    # The rotations repeat every cycle: one formatted tail per frame of the cycle.
    cycle_frames = max(1, int(round(args.cycle * args.rate)))
    def tail(phase, amplitude):
        values = []
        for index, (name, _, _, _) in enumerate(joints):
            z, y, x = pose_angles(name, phase, amplitude)
            if index == 0:
                values += [0.0, 2.0 * amplitude * math.sin(4 * math.pi * phase), 0.0]  # z, y, x
            else:
                values += [z, y, x]
        return " ".join(f"{v:.4f}" for v in values)

    tails = [tail(k / cycle_frames, 1.0) for k in range(cycle_frames)]
    standing = tail(0.0, 0.0)
    # The walk ends at a whole cycle and the actor stands still for --stop seconds (the take's
    # second phase: `analyze` measures a walk>stop transition).
    stop_frames = int(round(args.stop * args.rate))
    walk_frames = max(cycle_frames, (frames - stop_frames) // cycle_frames * cycle_frames)
    with open(args.out, "w", encoding="ascii", newline="\n") as f:
        f.write(hierarchy_text(joints, ends))
        f.write(f"MOTION\nFrames: {frames}\nFrame Time: {dt:.10f}\n")
        speed_cm = 100.0 * args.speed
        chunk = []
        for i in range(frames):
            if i < walk_frames:
                k = i % cycle_frames
                bob = 2.0 * math.cos(4 * math.pi * k / cycle_frames)
                # Facing +Z (the feet's offsets point +Z), walking along +Z.
                chunk.append(f"0.0000 {95.0 + bob:.4f} {speed_cm * i * dt:.4f} {tails[k]}\n")
            else:
                chunk.append(f"0.0000 97.0000 {speed_cm * walk_frames * dt:.4f} {standing}\n")
            if len(chunk) >= 4096:
                f.write("".join(chunk))
                chunk.clear()
        f.write("".join(chunk))
    if args.manifest:
        folder = os.path.dirname(os.path.abspath(args.out))
        with open(os.path.join(folder, "MANIFEST.tsv"), "w", encoding="ascii") as m:
            m.write("file\tsubject\tactions\n")
            m.write(f"{os.path.basename(args.out)}\tlong1\twalk>stop\n")
    size = os.path.getsize(args.out)
    sys.stderr.write(f"{args.out}: {frames} frames of {args.joints} joints at {args.rate:g} Hz, "
                     f"{size / 1e6:.1f} MB\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
