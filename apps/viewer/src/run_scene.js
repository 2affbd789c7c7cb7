// One run's 3D content: the robot, its CoM (sphere: com_x|y|z, the robot's true CoM, or the torso
// link's CoM from the URDF when the log has no com_*) and the desired CoM com_des_x|y|z (ring), footholds, props, the true ground reaction force per foot grf_<side>_x|y|z and the
// estimator's grf_est_<side>_x|y|z (N, world, 3D vectors from the foot foot_<side>_x|y|z), the
// external force at that CoM: the truth f_ext_true_x|y|z and each logged observer's
// f_ext_<name>_x|y|z (N, world), side by side (4 cm apart across the true force), and the external
// torque, the truth tau_ext_true_x|y|z and each observer's tau_ext_<name>_x|y|z (N m, world, axis
// by the right-hand rule; double-headed arrows) from TORQUE_ANCHOR_M above the CoM, in the
// colour of the same observer's force. update() allocates nothing (it runs every frame).
import * as THREE from 'three';
import { RobotView } from './robot_view.js';
import { ForceArrow } from './force_arrows.js';
import { Footholds } from './footholds.js';
import { PropsView } from './props_view.js';
import { observerNames } from './column_sets.js';

export const GRF_M_PER_N = 0.003;       // 85 N (the robot's weight) -> 0.25 m
export const EXT_M_PER_N = 0.03;        // 10 N -> 0.3 m
export const TORQUE_M_PER_NM = 0.1;     // 2 N m -> 0.2 m
export const TORQUE_ANCHOR_M = 0.25;    // torque arrows start this far above the CoM (world z)
const OBSERVER_COLORS = [0x1f77b4, 0x2ca02c, 0x9467bd, 0x17becf, 0xe377c2, 0x8c564b, 0xbcbd22];
export const TRUTH_COLOR = 0xd62728;

const cssColor = (c) => '#' + c.toString(16).padStart(6, '0');

// A text label (the run's name) as a sprite that always faces the camera.
function label(text) {
  const c = document.createElement('canvas');
  c.width = 256; c.height = 64;
  const g = c.getContext('2d');
  g.fillStyle = 'rgba(35,48,66,0.85)';
  g.fillRect(0, 0, 256, 64);
  g.fillStyle = '#ffffff';
  g.font = 'bold 34px sans-serif';
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.fillText(text, 128, 32);
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(c), depthTest: false }));
  sprite.scale.set(0.24, 0.06, 1);
  sprite.renderOrder = 11;
  return sprite;
}

export class RunScene {
  // labelled: show the run's name above its robot (pages comparing runs).
  constructor(scene, run, offsetY = 0, labelled = false) {
    this.run = run;
    this.robot = new RobotView(run.urdf, offsetY);
    scene.add(this.robot.robot);
    this.offsetY = offsetY;
    this.comMark = new THREE.Mesh(new THREE.SphereGeometry(0.018, 16, 12), new THREE.MeshBasicMaterial({ color: 0x111111 }));
    this.comDes = new THREE.Mesh(new THREE.TorusGeometry(0.03, 0.005, 8, 24), new THREE.MeshBasicMaterial({ color: 0x00a0a0 }));
    this.comDes.visible = run.has('com_des_x');
    scene.add(this.comMark, this.comDes);
    this.label = labelled ? label(run.name) : null;
    if (this.label) scene.add(this.label);
    this.footholds = new Footholds(scene, run, offsetY);
    this.props = new PropsView(scene, run, offsetY);
    this.grf = [];
    for (const side of ['left', 'right']) {
      this.grf.push({ side, cols: `grf_${side}_`, arrow: new ForceArrow(scene, 0xe08a00, GRF_M_PER_N, `true GRF ${side}`) });
      if (run.has(`grf_est_${side}_x`))
        this.grf.push({ side, cols: `grf_est_${side}_`, arrow: new ForceArrow(scene, 0x5a5a5a, GRF_M_PER_N, `estimated GRF ${side}`) });
    }
    this.external = [];
    this.torques = [];
    const sources = [...(run.has('f_ext_true_x') ? [{ name: 'true', color: TRUTH_COLOR, label: 'true external' }] : []),
      ...observerNames(run).map((name, i) => ({ name, color: OBSERVER_COLORS[i % OBSERVER_COLORS.length], label: `${name} estimate:` }))];
    for (const src of sources) {
      this.external.push({ name: src.name, cols: this.columns(`f_ext_${src.name}_`), arrow: new ForceArrow(scene, src.color, EXT_M_PER_N, `${src.label} force`, true) });
      if (run.has(`tau_ext_${src.name}_x`))
        this.torques.push({ name: src.name, cols: this.columns(`tau_ext_${src.name}_`), arrow: new ForceArrow(scene, src.color, TORQUE_M_PER_NM, `${src.label} torque`, true, true) });
    }
    for (const g of this.grf) { g.cols = this.columns(g.cols); g.foot = this.columns(`foot_${g.side}_`); }
    this.comCols = this.columns('com_');
    this.comDesCols = this.columns('com_des_');
    this.torqueAnchor = new THREE.Mesh(new THREE.SphereGeometry(0.008, 8, 6), new THREE.MeshBasicMaterial({ color: 0x555555 }));
    this.torqueAnchor.visible = false;
    scene.add(this.torqueAnchor);
    // Scratch values reused by update().
    this.com = new THREE.Vector3();
    this.origin = new THREE.Vector3();
    this.across = new THREE.Vector3();
    this.values = [0, 0, 0];
  }

  // The x, y, z columns of a prefix (Float32Array or Float64Array each), or null if one is missing.
  columns(prefix) {
    const c = ['x', 'y', 'z'].map((a) => this.run.col(prefix + a));
    return c.every((x) => x) ? c : null;
  }

  // Row `row` of three columns into the scratch array (null when the columns are missing).
  vec(cols, row) {
    if (!cols) return null;
    const v = this.values;
    v[0] = cols[0][row]; v[1] = cols[1][row]; v[2] = cols[2][row];
    return v;
  }

  update(t) {
    const run = this.run;
    const row = run.rowAt(t);
    this.row = row;
    this.robot.apply(run, row);
    const c = this.vec(this.comCols, row);
    const com = c ? this.com.set(c[0], c[1] + this.offsetY, c[2]) : this.robot.torsoComWorld(this.com);
    this.comMark.position.copy(com);
    if (this.comDes.visible && this.comDesCols) {
      const d = this.vec(this.comDesCols, row);
      this.comDes.position.set(d[0], d[1] + this.offsetY, d[2]);
    }
    const torso = this.robot.robot.position;
    if (this.label) this.label.position.set(torso.x, torso.y, torso.z + 0.22);
    this.footholds.update(t);
    this.props.update(row, this.robot.robot);
    for (const g of this.grf) {
      const p = this.vec(g.foot, row);
      const origin = p ? this.origin.set(p[0], p[1] + this.offsetY, p[2]) : null;
      g.arrow.set(origin, this.vec(g.cols, row));
    }
    // Side by side: 4 cm apart across the true force (horizontal, perpendicular to it; world x
    // when the truth is under 1 N horizontally), so equal estimates do not hide each other.
    const ft = this.vec(this.external.length && this.external[0].name === 'true' ? this.external[0].cols : null, row);
    const across = ft && Math.hypot(ft[0], ft[1]) > 1 ? this.across.set(-ft[1], ft[0], 0).normalize() : this.across.set(1, 0, 0);
    for (let i = 0; i < this.external.length; ++i)
      this.external[i].arrow.set(this.origin.copy(com).addScaledVector(across, 0.04 * i), this.vec(this.external[i].cols, row));
    this.torqueAnchor.visible = this.torques.length > 0;
    this.torqueAnchor.position.set(com.x, com.y, com.z + TORQUE_ANCHOR_M);
    for (let i = 0; i < this.torques.length; ++i)
      this.torques[i].arrow.set(this.origin.copy(this.torqueAnchor.position).addScaledVector(across, 0.04 * i), this.vec(this.torques[i].cols, row));
    return row;
  }

  torsoPosition() { return this.robot.robot.position; }

  // The legend: one line per source of the external wrench (its force and torque share its
  // colour), a line saying how force and torque are drawn, then the contact forces and CoMs.
  // color null: a line of text without a swatch.
  legend() {
    const wrench = this.external.map((e) => ({ label: e.name === 'true' ? 'true external force / torque' : `${e.name} estimate`, color: cssColor(e.arrow.color) }));
    const how = this.external.length === 0 ? [] : [{
      label: `force: at the CoM, ${EXT_M_PER_N * 100} cm/N` + (this.torques.length
        ? `; torque: double head, ${TORQUE_ANCHOR_M} m above the CoM, ${TORQUE_M_PER_NM * 100} cm/(N m)` : ''),
      color: null,
    }];
    return wrench.concat(how, [{ label: `true GRF (${GRF_M_PER_N * 1000} mm/N)`, color: cssColor(0xe08a00) }, { label: 'estimated GRF', color: cssColor(0x5a5a5a) },
      { label: this.run.has('com_x') ? 'CoM' : 'torso CoM', color: '#111111' }, { label: 'desired CoM', color: '#00a0a0' }]);
  }

  // The external-force arrows now on screen: [{name, newtons}] (for the self-check).
  externalArrows() {
    return this.external.filter((e) => e.arrow.helper.visible).map((e) => ({ name: e.name, newtons: e.arrow.magnitude }));
  }

  // Every arrow now on screen with the vector it draws, read back from the scene (for the
  // self-check): {force: {name: [x, y, z] N}, torque: {name: [x, y, z] N m}, grf: {label: [x, y, z] N}}.
  arrowVectors() {
    const shown = (list, key) => Object.fromEntries(list.filter((e) => e.arrow.helper.visible).map((e) => [e[key], e.arrow.shown()]));
    return { force: shown(this.external, 'name'), torque: shown(this.torques, 'name'),
      grf: shown(this.grf.map((g) => ({ label: g.arrow.label, arrow: g.arrow })), 'label') };
  }
}
