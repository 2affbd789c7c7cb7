// One run's 3D content: the robot, its CoM (sphere: com_x|y|z, the robot's true CoM, or the torso
// link's CoM from the URDF when the log has no com_*) and the desired CoM com_des_x|y|z (ring), footholds, props, the true ground reaction force per foot grf_<side>_x|y|z and the
// estimator's grf_est_<side>_x|y|z (N, world, from the foot foot_<side>_x|y|z), and the external
// force at that CoM: the truth f_ext_true_x|y|z and each logged observer's f_ext_<name>_x|y|z
// (N, world), side by side (4 cm apart across the true force).
import * as THREE from 'three';
import { RobotView } from './robot_view.js';
import { ForceArrow } from './force_arrows.js';
import { Footholds } from './footholds.js';
import { PropsView } from './props_view.js';
import { observerNames } from './column_sets.js';

export const GRF_M_PER_N = 0.003;       // 85 N (the robot's weight) -> 0.25 m
export const EXT_M_PER_N = 0.03;        // 10 N -> 0.3 m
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
    if (run.has('f_ext_true_x')) this.external.push({ name: 'true', arrow: new ForceArrow(scene, TRUTH_COLOR, EXT_M_PER_N, 'true external force', true) });
    observerNames(run).forEach((name, i) => {
      this.external.push({ name, arrow: new ForceArrow(scene, OBSERVER_COLORS[i % OBSERVER_COLORS.length], EXT_M_PER_N, `${name} estimate`, true) });
    });
  }

  vec(prefix, row) {
    return ['x', 'y', 'z'].map((a) => this.run.value(prefix + a, row));
  }

  update(t) {
    const run = this.run;
    const row = run.rowAt(t);
    this.row = row;
    this.robot.apply(run, row);
    const c = this.vec('com_', row);
    const com = c.every((v) => v !== undefined) ? new THREE.Vector3(c[0], c[1] + this.offsetY, c[2]) : this.robot.torsoComWorld();
    this.comMark.position.copy(com);
    if (this.comDes.visible) {
      const d = this.vec('com_des_', row);
      this.comDes.position.set(d[0], d[1] + this.offsetY, d[2]);
    }
    if (this.label) this.label.position.set(this.robot.robot.position.x, this.robot.robot.position.y, this.robot.robot.position.z + 0.22);
    this.footholds.update(t);
    this.props.update(row, this.robot.robot);
    for (const g of this.grf) {
      const p = this.vec(`foot_${g.side}_`, row);
      const origin = p.every((x) => x !== undefined) ? new THREE.Vector3(p[0], p[1] + this.offsetY, p[2]) : null;
      g.arrow.set(origin, origin ? this.vec(g.cols, row) : undefined);
    }
    // Side by side: 4 cm apart across the true force (horizontal, perpendicular to it; world x
    // when the truth is under 1 N horizontally), so equal estimates do not hide each other.
    const ft = this.vec('f_ext_true_', row);
    const across = ft.every((v) => v !== undefined) && Math.hypot(ft[0], ft[1]) > 1
      ? new THREE.Vector3(-ft[1], ft[0], 0).normalize() : new THREE.Vector3(1, 0, 0);
    this.external.forEach((e, i) => {
      const origin = com.clone().addScaledVector(across, 0.04 * i);
      e.arrow.set(origin, this.vec(`f_ext_${e.name}_`, row));
    });
    return row;
  }

  torsoPosition() { return this.robot.robot.position; }

  legend() {
    return this.external.map((e) => ({ label: e.arrow.label, color: cssColor(e.arrow.color) }))
      .concat([{ label: 'true GRF', color: cssColor(0xe08a00) }, { label: 'estimated GRF', color: cssColor(0x5a5a5a) },
        { label: this.run.has('com_x') ? 'CoM' : 'torso CoM', color: '#111111' }, { label: 'desired CoM', color: '#00a0a0' }]);
  }

  // The external-force arrows now on screen: [{name, newtons}] (for the self-check).
  externalArrows() {
    return this.external.filter((e) => e.arrow.helper.visible).map((e) => ({ name: e.name, newtons: e.arrow.magnitude }));
  }
}
