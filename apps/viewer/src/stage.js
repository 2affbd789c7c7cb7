// The 3D stage: renderer (WebGL, shadows), world-frame scene (z up, x forward, y left, metres),
// ground plane (200 m square) with a 0.1 m grid, lights, and a camera that follows a target (the torso)
// while the user orbits it (OrbitControls: drag to rotate, wheel to zoom, right-drag to pan).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

// The ground's grid as a texture (one quad, cheap to fill even in a software renderer): a
// 1 m tile with a line every 0.1 m and a darker one on the metre, repeated over the plane.
function gridTexture() {
  const n = 512, c = document.createElement('canvas');
  c.width = c.height = n;
  const g = c.getContext('2d');
  g.fillStyle = '#d9dde3';
  g.fillRect(0, 0, n, n);
  for (let i = 0; i < 10; ++i) {
    const x = (i * n) / 10;
    g.fillStyle = i === 0 ? '#7d8691' : '#b0b6be';
    const w = i === 0 ? 6 : 3;
    g.fillRect(x, 0, w, n);
    g.fillRect(0, x, n, w);
  }
  const t = new THREE.CanvasTexture(c);
  t.wrapS = t.wrapT = THREE.RepeatWrapping;
  t.colorSpace = THREE.SRGBColorSpace;
  return t;
}

// True when WebGL runs in a software renderer (SwiftShader, llvmpipe; headless Chromium): the
// stage then renders without antialiasing (MSAA), with hard shadows and without fog, which cost
// most of a frame there (measured: 4.5 -> ~20 frames/s on a loaded 2-core machine).
function softwareRenderer() {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return true;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
  const lose = gl.getExtension('WEBGL_lose_context');
  if (lose) lose.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
}

export class Stage {
  constructor(container) {
    this.container = container;
    this.software = softwareRenderer();
    this.renderer = new THREE.WebGLRenderer({ antialias: !this.software });
    this.scale = 1;
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.shadowMap.enabled = true;
    // A software renderer spends most of a frame on per-pixel work: hard shadows and no fog there.
    this.renderer.shadowMap.type = this.software ? THREE.BasicShadowMap : THREE.PCFShadowMap;
    container.appendChild(this.renderer.domElement);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xeef1f5);
    if (!this.software) this.scene.fog = new THREE.Fog(0xeef1f5, 4, 12);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(-0.9, -1.3, 0.75);

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
    this.sun = new THREE.DirectionalLight(0xffffff, 2.2);
    this.sun.position.set(1.5, -1.0, 3.0);
    this.sun.castShadow = true;
    // 3 m x 3 m of shadow: 3 mm (1024 texels) per texel, 6 mm (512) in a software renderer, where
    // the shadow pass (cleared and drawn every frame) cost half the frame rate at 1024.
    const shadowTexels = this.software ? 512 : 1024;
    this.sun.shadow.mapSize.set(shadowTexels, shadowTexels);
    const s = this.sun.shadow.camera;
    s.left = -1.5; s.right = 1.5; s.top = 1.5; s.bottom = -1.5; s.near = 0.1; s.far = 10;
    this.scene.add(this.sun, this.sun.target);

    const size = 200;  // m
    const grid = gridTexture();
    grid.repeat.set(size, size);
    const ground = new THREE.Mesh(new THREE.PlaneGeometry(size, size), new THREE.MeshLambertMaterial({ map: grid }));
    ground.receiveShadow = true;
    this.scene.add(ground);

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 0, 0.35);
    this.controls.update();
    this.follow = new THREE.Vector3(0, 0, 0.35);
    this.step = new THREE.Vector3();  // scratch of followTarget
    this.resize();
    window.addEventListener('resize', () => this.resize());
  }

  // Resolution scale of the canvas (1: full). Playback lowers it when frames come too slowly
  // (a software renderer is bound by the number of pixels); a pause restores it.
  setScale(scale) {
    if (scale === this.scale) return;
    this.scale = scale;
    this.renderer.setPixelRatio((window.devicePixelRatio || 1) * scale);
    this.resize();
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
    const d = this.step.subVectors(p, this.follow);
    this.follow.copy(p);
    this.camera.position.add(d);
    this.controls.target.add(d);
    this.sun.target.position.set(p.x, p.y, 0);
    this.sun.position.set(p.x + 1.5, p.y - 1.0, 3.0);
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
