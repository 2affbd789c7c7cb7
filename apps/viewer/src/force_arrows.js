// Force arrows: one three.js ArrowHelper per logged force (N, world frame), drawn from a point
// (m, world) with length |F| * metresPerNewton; hidden below 0.2 N. A torque (N m) is drawn the
// same way along its axis (right-hand rule) with its own scale.
import * as THREE from 'three';

export const ARROW_MIN_N = 0.2;

export class ForceArrow {
  // onTop: drawn over everything (no depth test), so an arrow inside the torso stays visible.
  constructor(scene, color, metresPerNewton, label, onTop = false) {
    this.label = label;
    this.color = color;
    this.scale = metresPerNewton;
    this.helper = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.1, color, 0.04, 0.025);
    this.helper.line.material.linewidth = 2;
    this.helper.visible = false;
    if (onTop) {
      for (const m of [this.helper.line.material, this.helper.cone.material]) m.depthTest = false;
      this.helper.renderOrder = 10;
    }
    this.magnitude = 0;
    scene.add(this.helper);
  }

  // origin: THREE.Vector3 (m); f: [fx, fy, fz] (N, world) or undefined to hide.
  set(origin, f) {
    if (!f || f.some((x) => x === undefined || !Number.isFinite(x))) { this.helper.visible = false; this.magnitude = 0; return; }
    const v = new THREE.Vector3(f[0], f[1], f[2]);
    this.magnitude = v.length();
    if (this.magnitude < ARROW_MIN_N) { this.helper.visible = false; return; }
    const len = this.magnitude * this.scale;
    this.helper.position.copy(origin);
    this.helper.setDirection(v.normalize());
    this.helper.setLength(len, Math.min(0.05, 0.35 * len), Math.min(0.03, 0.2 * len));
    this.helper.visible = true;
  }
}
