// Footholds: where each foot touched down, as flat discs on the ground, shown once the replay
// has passed the touch-down. A touch-down is a row where the foot's true vertical contact force
// grf_<side>_z (N) rises through TOUCHDOWN_N; the disc sits at foot_<side>_x|y (m, world).
import * as THREE from 'three';

export const TOUCHDOWN_N = 5.0;
const SIDES = { left: 0x2e9e5b, right: 0x8a4fbf };

export function findTouchdowns(run, side) {
  const fz = run.col(`grf_${side}_z`), x = run.col(`foot_${side}_x`), y = run.col(`foot_${side}_y`);
  if (!fz || !x || !y) return [];
  const out = [];
  for (let i = 1; i < run.rows; ++i)
    if (fz[i - 1] < TOUCHDOWN_N && fz[i] >= TOUCHDOWN_N) out.push({ t: run.t[i], x: x[i], y: y[i], side });
  return out;
}

export class Footholds {
  constructor(scene, run, offsetY = 0) {
    this.marks = [];
    const geometry = new THREE.CircleGeometry(0.025, 24);
    for (const side of Object.keys(SIDES)) {
      const material = new THREE.MeshBasicMaterial({ color: SIDES[side], transparent: true, opacity: 0.75 });
      for (const td of findTouchdowns(run, side)) {
        const m = new THREE.Mesh(geometry, material);
        m.position.set(td.x, td.y + offsetY, 0.001);
        m.visible = false;
        scene.add(m);
        this.marks.push({ t: td.t, mesh: m });
      }
    }
  }

  update(t) { for (const m of this.marks) m.mesh.visible = m.t <= t; }
  visibleCount() { return this.marks.filter((m) => m.mesh.visible).length; }
}
