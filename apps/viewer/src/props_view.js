// The props of the paper's load experiments when the run had them (plants/plant_config.h):
// - the cart (log columns cart_x|y|z: the rope end on the cart, m, world; rope_tension, N): a
//   0.3 x 0.2 x 0.15 m box resting on the ground under the rope end, and the rope from the
//   torso's tie point (-0.10, 0, 0.0635) m in the torso frame to the cart, red while taut;
// - the box (log column box_attached, 0/1): a 0.12 m cube centred 0.19 m above the torso origin
//   in the torso frame while attached.
import * as THREE from 'three';

const ROPE_TIE_TORSO = new THREE.Vector3(-0.10, 0, 0.0635);
const BOX_CENTRE_TORSO = new THREE.Vector3(0, 0, 0.19);

export class PropsView {
  constructor(scene, run, offsetY = 0) {
    this.run = run;
    this.offsetY = offsetY;
    this.cart = null; this.box = null;
    this.end = new THREE.Vector3(); this.tie = new THREE.Vector3();  // scratch (update allocates nothing)
    if (run.has('cart_x') && run.has('cart_y') && run.has('cart_z')) {
      this.cart = new THREE.Mesh(new THREE.BoxGeometry(0.3, 0.2, 0.15), new THREE.MeshLambertMaterial({ color: 0x7a5a3a }));
      this.cart.castShadow = true;
      const geo = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
      this.rope = new THREE.Line(geo, new THREE.LineBasicMaterial({ color: 0x444444 }));
      scene.add(this.cart, this.rope);
    }
    if (run.has('box_attached')) {
      this.box = new THREE.Mesh(new THREE.BoxGeometry(0.12, 0.12, 0.12), new THREE.MeshLambertMaterial({ color: 0xc9a227 }));
      this.box.castShadow = true;
      this.box.visible = false;
      scene.add(this.box);
    }
  }

  update(row, torso) {
    if (this.cart) {
      const end = this.end.set(this.run.value('cart_x', row), this.run.value('cart_y', row) + this.offsetY, this.run.value('cart_z', row));
      this.cart.position.set(end.x - 0.15, end.y, 0.075);
      const tie = this.tie.copy(ROPE_TIE_TORSO).applyMatrix4(torso.matrixWorld);
      const a = this.rope.geometry.attributes.position;
      a.setXYZ(0, tie.x, tie.y, tie.z);
      a.setXYZ(1, end.x, end.y, end.z);
      a.needsUpdate = true;
      this.rope.geometry.computeBoundingSphere();
      const taut = (this.run.value('rope_tension', row) || 0) > 0;
      this.rope.material.color.setHex(taut ? 0xd0302a : 0x444444);
    }
    if (this.box) {
      this.box.visible = this.run.value('box_attached', row) > 0.5;
      this.box.position.copy(BOX_CENTRE_TORSO).applyMatrix4(torso.matrixWorld);
      this.box.quaternion.copy(torso.quaternion);
    }
  }
}
