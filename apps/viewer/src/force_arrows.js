// Force arrows: one three.js ArrowHelper per logged force (N, world frame), drawn from a point
// (m, world) with length |F| * metresPerNewton; hidden below 0.2 N. A torque (N m) is drawn the
// same way along its axis (right-hand rule) with its own scale and a double head (the moment
// vector's usual notation); hidden below 0.2 N m.
import * as THREE from 'three';

export const ARROW_MIN_N = 0.2;

export class ForceArrow {
  // onTop: drawn over everything (no depth test), so an arrow inside the torso stays visible.
  // doubleHead: a second cone below the tip (a torque).
  constructor(scene, color, metresPerNewton, label, onTop = false, doubleHead = false) {
    this.label = label;
    this.color = color;
    this.scale = metresPerNewton;
    this.helper = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.1, color, 0.04, 0.025);
    this.helper.line.material.linewidth = 2;
    this.helper.visible = false;
    this.cone2 = null;
    if (doubleHead) {
      this.cone2 = this.helper.cone.clone();
      this.helper.add(this.cone2);
    }
    if (onTop) {
      for (const m of [this.helper.line.material, this.helper.cone.material]) m.depthTest = false;
      this.helper.renderOrder = 10;
      this.helper.traverse((o) => { o.renderOrder = 10; });
    }
    this.magnitude = 0;
    this.direction = new THREE.Vector3();
    scene.add(this.helper);
  }

  // origin: THREE.Vector3 (m) or null to hide; f: [fx, fy, fz] (N, world) or undefined to hide.
  // Allocates nothing (called every frame).
  set(origin, f) {
    if (!origin || !f || !(Number.isFinite(f[0]) && Number.isFinite(f[1]) && Number.isFinite(f[2]))) { this.helper.visible = false; this.magnitude = 0; return; }
    const v = this.direction.set(f[0], f[1], f[2]);
    this.magnitude = v.length();
    if (this.magnitude < ARROW_MIN_N) { this.helper.visible = false; return; }
    const len = this.magnitude * this.scale;
    this.helper.position.copy(origin);
    this.helper.setDirection(v.divideScalar(this.magnitude));
    const head = Math.min(0.05, 0.35 * len);
    this.helper.setLength(len, head, Math.min(0.03, 0.2 * len));
    if (this.cone2) {
      this.cone2.scale.copy(this.helper.cone.scale);
      this.cone2.position.y = len - 0.8 * head;
    }
    this.helper.visible = true;
  }

  // The vector drawn (N or N m, world; [0, 0, 0] when hidden), read back from the arrow's
  // direction and length (for the self-check).
  shown() {
    if (!this.helper.visible) return [0, 0, 0];
    const d = this.direction.set(0, 1, 0).applyQuaternion(this.helper.quaternion).multiplyScalar(this.magnitude);
    return [d.x, d.y, d.z];
  }
}
