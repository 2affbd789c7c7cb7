// The robot from the run's URDF (urdf-loader): the floating base placed at the logged torso pose
// (base_x|y|z in m, world; roll, pitch, yaw in rad, ZYX: R = Rz(yaw) Ry(pitch) Rx(roll), torso to
// world) and every moving joint at its logged angle q_<joint name> (rad). Links without a visual
// show their collision shapes (BRAVER's feet are collision spheres only). Joint limits are not
// applied (the plant does not enforce them either). `offsetY` shifts the robot sideways (m) when a
// page compares several runs.
import * as THREE from 'three';
import URDFLoader from 'urdf-loader';

export const ROBOT_COLORS = { body: 0xf07a1a, legs: 0x2c5d9e, feet: 0x202428 };

export class RobotView {
  constructor(urdfText, offsetY = 0) {
    const loader = new URDFLoader();
    loader.parseCollision = true;
    this.robot = loader.parse(urdfText);
    this.offsetY = offsetY;
    this.joints = Object.values(this.robot.joints).filter((j) => j.jointType !== 'fixed');
    for (const j of this.joints) j.ignoreLimits = true;
    this.jointNames = this.joints.map((j) => j.name);
    this.styleMeshes();
    this.torsoCom = this.parseTorsoCom(urdfText);
  }

  // Lambert materials (diffuse): in a software renderer the physically based MeshStandardMaterial's
  // shader compile held the first frame for seconds.
  styleMeshes() {
    const rootLink = this.robot;
    const body = new THREE.MeshLambertMaterial({ color: ROBOT_COLORS.body });
    const legs = new THREE.MeshLambertMaterial({ color: ROBOT_COLORS.legs });
    const feet = new THREE.MeshLambertMaterial({ color: ROBOT_COLORS.feet });
    const linksWithVisual = new Set();
    this.robot.traverse((o) => { if (o.isURDFVisual && o.parent) linksWithVisual.add(o.parent); });
    this.robot.traverse((o) => {
      if (o.isURDFCollider) o.visible = !linksWithVisual.has(o.parent);
      if (!o.isMesh) return;
      let owner = o;
      while (owner && !owner.isURDFVisual && !owner.isURDFCollider) owner = owner.parent;
      const link = owner ? owner.parent : null;
      o.material = owner && owner.isURDFCollider ? feet : link === rootLink ? body : legs;
      o.castShadow = true;
    });
  }

  // The root link's <inertial><origin xyz> (the torso CoM in the torso frame, m).
  parseTorsoCom(urdfText) {
    const doc = new DOMParser().parseFromString(urdfText, 'text/xml');
    const link = [...doc.querySelectorAll('robot > link')].find((l) => l.getAttribute('name') === this.robot.urdfName);
    const origin = link && link.querySelector('inertial > origin');
    const xyz = origin && origin.getAttribute('xyz');
    const v = xyz ? xyz.trim().split(/\s+/).map(Number) : [0, 0, 0];
    return new THREE.Vector3(v[0] || 0, v[1] || 0, v[2] || 0);
  }

  // Applies row `row` of `run`; columns that are missing leave their part as it was.
  apply(run, row) {
    const x = run.value('base_x', row), y = run.value('base_y', row), z = run.value('base_z', row);
    if (x !== undefined && y !== undefined && z !== undefined) this.robot.position.set(x, y + this.offsetY, z);
    const r = run.value('roll', row), p = run.value('pitch', row), w = run.value('yaw', row);
    if (r !== undefined && p !== undefined && w !== undefined) this.robot.rotation.set(r, p, w, 'ZYX');
    if (this.jointRun !== run) { this.jointRun = run; this.jointCols = this.joints.map((j) => run.col('q_' + j.name)); }
    for (let i = 0; i < this.joints.length; ++i) if (this.jointCols[i]) this.joints[i].setJointValue(this.jointCols[i][row]);
    this.robot.updateMatrixWorld(true);
  }

  // World position of the torso CoM (m), where the logged external wrench is drawn, into target.
  torsoComWorld(target = new THREE.Vector3()) {
    return target.copy(this.torsoCom).applyMatrix4(this.robot.matrixWorld);
  }

  // What the scene shows, read back from the three.js objects (for the self-check): the torso
  // position (without the display offset), roll, pitch, yaw recovered from its quaternion, and each
  // joint's angle recovered from its rotation about its axis.
  readBack() {
    const e = new THREE.Euler().setFromQuaternion(this.robot.quaternion, 'ZYX');
    const joints = {};
    const rel = new THREE.Quaternion();
    for (const j of this.joints) {
      rel.copy(j.origQuaternion || new THREE.Quaternion()).invert().multiply(j.quaternion);
      const s = rel.x * j.axis.x + rel.y * j.axis.y + rel.z * j.axis.z;
      joints[j.name] = 2 * Math.atan2(s, rel.w);
    }
    const p = this.robot.position;
    return { base: [p.x, p.y - this.offsetY, p.z], rpy: [e.x, e.y, e.z], joints };
  }
}
