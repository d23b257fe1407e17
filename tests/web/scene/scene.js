// Draws the entities of foxglove.SceneUpdate messages (cubes, spheres, cylinders, STL models,
// lines) in the frames of foxglove.FrameTransforms, as Foxglove's 3D panel does: each entity in
// its frame_id, resolved through the transforms to `world`; z up. Lines are drawn as thin tubes
// (WebGL draws 1 px lines only), in the paths' colours.
import * as THREE from 'three';
import { STLLoader } from '/vendor/three/examples/jsm/loaders/STLLoader.js';

const doc = await (await fetch('/scene.json')).json();
const params = new URLSearchParams(location.search);
const drawn = { entities: 0, cubes: 0, spheres: 0, cylinders: 0, models: 0, lines: 0, unresolved: [] };

const v3 = (p) => new THREE.Vector3(p?.x ?? 0, p?.y ?? 0, p?.z ?? 0);
const quat = (q) => (q ? new THREE.Quaternion(q.x ?? 0, q.y ?? 0, q.z ?? 0, q.w ?? 0) : new THREE.Quaternion());
const matrix = (pose) => new THREE.Matrix4().compose(v3(pose?.position), quat(pose?.orientation), new THREE.Vector3(1, 1, 1));
const colour = (c) => ({ color: new THREE.Color(c?.r ?? 0, c?.g ?? 0, c?.b ?? 0), opacity: c?.a ?? 0 });

// A frame's pose in `world`: its transforms' chain (a frame nobody publishes is `world` itself
// only when it is named so).
function world(frameId, depth = 0) {
  if (frameId === 'world') return new THREE.Matrix4();
  const t = doc.frames[frameId];
  if (!t || depth > 64) return null;
  const parent = world(t.parent_frame_id, depth + 1);
  if (!parent) return null;
  return parent.multiply(new THREE.Matrix4().compose(v3(t.translation), quat(t.rotation), new THREE.Vector3(1, 1, 1)));
}

function material(c) {
  const { color, opacity } = colour(c);
  return new THREE.MeshStandardMaterial({ color, opacity, transparent: opacity < 1, roughness: 0.7, metalness: 0.1 });
}

function place(object, at, pose, scale) {
  const m = at.clone().multiply(matrix(pose));
  if (scale) m.multiply(new THREE.Matrix4().makeScale(scale.x, scale.y, scale.z));
  object.matrixAutoUpdate = false;
  object.matrix.copy(m);
  return object;
}

const scene = new THREE.Scene();
const loader = new STLLoader();
const unit = { cube: new THREE.BoxGeometry(1, 1, 1), sphere: new THREE.SphereGeometry(0.5, 32, 16) };
const lines = [];
for (const e of doc.entities) {
  const at = world(e.frame_id || 'world');
  if (!at) { drawn.unresolved.push(e.id); continue; }
  drawn.entities += 1;
  for (const c of e.cubes ?? []) {
    scene.add(place(new THREE.Mesh(unit.cube, material(c.color)), at, c.pose, v3(c.size)));
    drawn.cubes += 1;
  }
  for (const s of e.spheres ?? []) {
    scene.add(place(new THREE.Mesh(unit.sphere, material(s.color)), at, s.pose, v3(s.size)));
    drawn.spheres += 1;
  }
  for (const c of e.cylinders ?? []) {
    // Foxglove's cylinder: diameters x, y, height z along z; three.js's stands along y.
    const g = new THREE.CylinderGeometry(0.5 * (c.top_scale ?? 0), 0.5 * (c.bottom_scale ?? 0), 1, 32).rotateX(Math.PI / 2);
    scene.add(place(new THREE.Mesh(g, material(c.color)), at, c.pose, v3(c.size)));
    drawn.cylinders += 1;
  }
  for (const m of e.models ?? []) {
    if (m.media_type !== 'model/stl' || !m.data) continue;
    const bytes = Uint8Array.from(atob(m.data), (ch) => ch.charCodeAt(0));
    const g = loader.parse(bytes.buffer);
    g.computeVertexNormals();
    scene.add(place(new THREE.Mesh(g, material(m.color)), at, m.pose, m.scale ? v3(m.scale) : null));
    drawn.models += 1;
  }
  for (const l of e.lines ?? []) {
    const base = at.clone().multiply(matrix(l.pose));
    const points = (l.points ?? []).map((p) => v3(p).applyMatrix4(base));
    if (points.length > 1) lines.push({ points, color: l.color });
    drawn.lines += 1;
  }
}

// Light, floor and camera from the scene's extent.
const box = new THREE.Box3().setFromObject(scene);
for (const l of lines) for (const p of l.points) box.expandByPoint(p);
const size = box.getSize(new THREE.Vector3());
const centre = box.getCenter(new THREE.Vector3());
const extent = Math.max(size.x, size.y, size.z, 0.5);
const radius = 0.0025 * extent;
for (const l of lines) {
  const m = material(l.color);
  for (let i = 1; i < l.points.length; i++) {
    const a = l.points[i - 1], b = l.points[i];
    const d = b.clone().sub(a);
    if (d.length() < 1e-9) continue;
    const g = new THREE.CylinderGeometry(radius, radius, d.length(), 6);
    const tube = new THREE.Mesh(g, m);
    tube.position.copy(a.clone().add(b).multiplyScalar(0.5));
    tube.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.normalize());
    scene.add(tube);
  }
}
scene.add(new THREE.HemisphereLight(0xffffff, 0x303040, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 2.2);
sun.position.set(centre.x + extent, centre.y - extent, centre.z + 2 * extent);
scene.add(sun);
const grid = new THREE.GridHelper(Math.ceil(extent * 2), Math.ceil(extent * 2) * 4, 0x50505a, 0x2c2c34);
grid.rotateX(Math.PI / 2);
grid.position.set(Math.round(centre.x), Math.round(centre.y), box.min.z);
scene.add(grid);

const width = Number(params.get('w') || 1280), height = Number(params.get('h') || 720);
const camera = new THREE.PerspectiveCamera(40, width / height, 0.01, 100 * extent);
camera.up.set(0, 0, 1);
// Far enough for the scene's bounding sphere to fit the narrower field of view.
const fov = Math.min(camera.fov, camera.fov * camera.aspect) * Math.PI / 360;
const view = new THREE.Vector3(1.0, -1.35, 0.9).normalize().multiplyScalar(0.68 * (size.length() / 2) / Math.sin(fov));
camera.position.copy(centre).add(view);
camera.lookAt(centre);
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(width, height);
renderer.setClearColor(0x16161c);
document.body.prepend(renderer.domElement);
renderer.render(scene, camera);
document.getElementById('label').textContent = params.get('label') || '';
window.sceneDrawn = drawn;
