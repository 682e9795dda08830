// The peer of `stepgraph inspect --json FILE...` for docs/performance.md: three.js's BVHLoader
// parses each file (its whole hierarchy and every frame into keyframe tracks), then the script
// reports what inspect reports of a BVH: frames, frame time, duration, the joints with their
// parents and channels, the root's mean horizontal speed and every joint's world position at the
// first frame (the pose set from the tracks, matrices updated). One JSON array on stdout.
//
//   (cd tools/threejs-bvh && npm ci)   # three.js, the version package-lock.json pins
//   node tools/threejs-bvh/inspect.mjs FILE.bvh...
import { readFileSync } from 'node:fs';
import { Vector3 } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';

const loader = new BVHLoader();
const reports = [];
for (const file of process.argv.slice(2)) {
  try {
    const { skeleton, clip } = loader.parse(readFileSync(file, 'utf8'));
    const byName = new Map(skeleton.bones.map((b) => [b.name, b]));
    let frames = 0;
    let frameTimeS = 0;
    let rootSpeedMps = 0;
    for (const track of clip.tracks) {
      const dot = track.name.lastIndexOf('.');
      const bone = byName.get(track.name.slice(0, dot));
      const property = track.name.slice(dot + 1);
      const v = track.values;
      frames = Math.max(frames, track.times.length);
      if (track.times.length > 1) frameTimeS = track.times[1] - track.times[0];
      if (property === 'position') {
        bone.position.set(v[0], v[1], v[2]);
        if (bone === skeleton.bones[0] && track.times.length > 1) {
          let path = 0;
          for (let i = 3; i < v.length; i += 3) path += Math.hypot(v[i] - v[i - 3], v[i + 2] - v[i - 1]);
          rootSpeedMps = path / (track.times[track.times.length - 1] - track.times[0]);
        }
      } else if (property === 'quaternion') {
        bone.quaternion.set(v[0], v[1], v[2], v[3]);
      }
    }
    skeleton.bones[0].updateMatrixWorld(true);
    const p = new Vector3();
    reports.push({
      file,
      ok: true,
      frames,
      frame_time_s: frameTimeS,
      duration_s: clip.duration,
      joints: skeleton.bones.map((b) => ({ name: b.name, parent: b.parent && b.parent.isBone ? b.parent.name : null })),
      root_speed: rootSpeedMps,
      positions: { 0: Object.fromEntries(skeleton.bones.map((b) => [b.name, b.getWorldPosition(p).toArray()])) },
    });
  } catch (e) {
    reports.push({ file, ok: false, error: String(e) });
  }
}
process.stdout.write(JSON.stringify(reports, null, 2) + '\n');
