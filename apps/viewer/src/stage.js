// The 3D stage: renderer (WebGL, shadows), world-frame scene (z up, x forward, y left, metres),
// ground plane with a 0.1 m grid, lights, and a camera that follows a target (the torso)
// while the user orbits it (OrbitControls: drag to rotate, wheel to zoom, right-drag to pan).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

// Lines in the plane z = 0 every `step` m out to +-`half` m; every tenth line darker. Each line
// is drawn as 0.5 m pieces: SwiftShader (headless Chromium) drops a whole line that reaches
// behind the camera instead of clipping it.
function groundGrid(half, step) {
  const minor = [], major = [];
  const n = Math.round(half / step), piece = 0.5;
  for (let i = -n; i <= n; ++i) {
    const k = i * step, target = i % 10 === 0 ? major : minor;
    for (let a = -half; a < half - 1e-9; a += piece)
      target.push(a, k, 0, a + piece, k, 0, k, a, 0, k, a + piece, 0);
  }
  const group = new THREE.Group();
  for (const [points, color] of [[minor, 0xb0b6be], [major, 0x7d8691]]) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
    group.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color })));
  }
  group.position.z = 0.0005;
  return group;
}

export class Stage {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    container.appendChild(this.renderer.domElement);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xeef1f5);
    this.scene.fog = new THREE.Fog(0xeef1f5, 4, 12);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(-0.9, -1.3, 0.75);

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
    this.sun = new THREE.DirectionalLight(0xffffff, 2.2);
    this.sun.position.set(1.5, -1.0, 3.0);
    this.sun.castShadow = true;
    this.sun.shadow.mapSize.set(2048, 2048);
    const s = this.sun.shadow.camera;
    s.left = -1.5; s.right = 1.5; s.top = 1.5; s.bottom = -1.5; s.near = 0.1; s.far = 10;
    this.scene.add(this.sun, this.sun.target);

    const ground = new THREE.Mesh(new THREE.PlaneGeometry(200, 200), new THREE.MeshLambertMaterial({ color: 0xd9dde3 }));
    ground.receiveShadow = true;
    this.scene.add(ground);
    this.grid = groundGrid(10, 0.1);
    this.scene.add(this.grid);

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 0, 0.35);
    this.controls.update();
    this.follow = new THREE.Vector3(0, 0, 0.35);
    this.resize();
    window.addEventListener('resize', () => this.resize());
  }

  resize() {
    const w = this.container.clientWidth || 640, h = this.container.clientHeight || 480;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  // Moves the camera and its orbit target by the target's displacement, so the torso stays in
  // view at the distance and angle the user chose; the sun's shadow box follows as well.
  followTarget(p) {
    const d = new THREE.Vector3().subVectors(p, this.follow);
    this.follow.copy(p);
    this.camera.position.add(d);
    this.controls.target.add(d);
    this.sun.target.position.set(p.x, p.y, 0);
    this.sun.position.set(p.x + 1.5, p.y - 1.0, 3.0);
    this.grid.position.set(Math.round(p.x), Math.round(p.y), 0.0005);  // whole metres: the lines stay on the world grid
  }

  render() {
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
  }

  // True when WebGL rendering works (a context exists and is not lost).
  webglOk() {
    const gl = this.renderer.getContext();
    return !!gl && !gl.isContextLost();
  }
}
