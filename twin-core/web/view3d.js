// The 3D view: every shown robot's links (from the kind's URDF geometry, posed by the twin's
// FK) in its cell (the kind's scene objects). World frame: z up, metres.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';

const BACKGROUND = 0x1b2330;
const LINK_COLORS = [0xe8a33d, 0xc9ccd1, 0x5b8def, 0xc9ccd1, 0xe8a33d, 0x8fd694, 0xc9ccd1, 0xe8a33d, 0x9aa4b1, 0xd0d4da, 0xe8a33d];
const SCENE_COLOR = 0x6f7c8c;
const CELL_GAP = 1.5;

function box3OfScene(model) {
  const b = new THREE.Box3();
  for (const s of model.scene) {
    const p = new THREE.Vector3(...s.position);
    const g = s.geometry;
    const r = g.type === 'box' ? Math.max(...g.size) / 2 : (g.radius || 0.1) + (g.length || 0) / 2;
    b.expandByPoint(p.clone().addScalar(r));
    b.expandByPoint(p.clone().addScalar(-r));
  }
  // The robot's reach around its base.
  b.expandByPoint(new THREE.Vector3(-0.6, -0.6, 0));
  b.expandByPoint(new THREE.Vector3(0.6, 0.6, 1.0));
  return b;
}

export class View3D {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    container.appendChild(this.renderer.domElement);
    this.renderer.domElement.tabIndex = 0;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(BACKGROUND);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.05, 500);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(6, -8, 6);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = true;
    this.controls.screenSpacePanning = true;
    this.scene.add(new THREE.HemisphereLight(0xdfe8f5, 0x30343a, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(5, -6, 12);
    this.scene.add(sun);
    const fill = new THREE.DirectionalLight(0xa0b4ff, 0.5);
    fill.position.set(-6, 8, 4);
    this.scene.add(fill);
    this.models = new Map();   // kind -> Promise<model>
    this.meshes = new Map();   // url -> Promise<BufferGeometry>
    this.robots = new Map();   // robot -> {group, links, kind, offset}
    this.layoutKey = '';
    this.frames = 0;           // frames drawn with robots in them (the page's test reads it)
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
    const loop = () => {
      this.controls.update();
      this.renderer.render(this.scene, this.camera);
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  }

  resize() {
    const w = Math.max(this.container.clientWidth, 1), h = Math.max(this.container.clientHeight, 1);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  model(kind) {
    if (!this.models.has(kind)) {
      this.models.set(kind, fetch(`/api/kinds/${kind}/model`).then(r => {
        if (!r.ok) throw new Error(`model of ${kind}: HTTP ${r.status}`);
        return r.json();
      }));
    }
    return this.models.get(kind);
  }

  stl(url) {
    if (!this.meshes.has(url)) {
      this.meshes.set(url, fetch(url).then(r => r.arrayBuffer()).then(b => {
        const g = new STLLoader().parse(b);
        g.computeVertexNormals();
        return g;
      }));
    }
    return this.meshes.get(url);
  }

  shapeMesh(shape, material) {
    const g = shape.geometry;
    const holder = new THREE.Group();
    holder.position.set(...shape.position);
    holder.quaternion.set(...shape.quaternion);
    let geom = null;
    if (g.type === 'box') geom = new THREE.BoxGeometry(...g.size);
    else if (g.type === 'sphere') geom = new THREE.SphereGeometry(g.radius, 24, 16);
    else if (g.type === 'cylinder') geom = new THREE.CylinderGeometry(g.radius, g.radius, g.length, 32).rotateX(Math.PI / 2);
    else if (g.type === 'capsule') geom = new THREE.CapsuleGeometry(g.radius, g.length, 6, 24).rotateX(Math.PI / 2);
    if (geom) {
      holder.add(new THREE.Mesh(geom, material));
    } else if (g.type === 'mesh') {
      this.stl(`/meshes/${g.path}`).then(sg => {
        const m = new THREE.Mesh(sg, material);
        m.scale.set(...g.scale);
        holder.add(m);
      }).catch(e => console.warn(`mesh ${g.path}: ${e}`));
    }
    return holder;
  }

  // Shows `list` ([{robot, kind}]) laid out cell by cell along x (one cell when alone).
  async show(list) {
    const key = list.map(r => `${r.robot}:${r.kind}`).join(',');
    if (key === this.layoutKey) return;
    this.layoutKey = key;
    for (const r of this.robots.values()) this.scene.remove(r.group);
    this.robots.clear();
    // Cells in rows of ceil(sqrt(n)), each row as deep as its deepest cell.
    const perRow = Math.max(Math.ceil(Math.sqrt(list.length)), 1);
    let x = 0, y = 0, rowDepth = 0, inRow = 0;
    const all = new THREE.Box3();
    for (const r of list) {
      const model = await this.model(r.kind);
      if (this.layoutKey !== key) return; // superseded while loading
      const cell = box3OfScene(model);
      if (inRow === perRow) { x = 0; y -= rowDepth + CELL_GAP; rowDepth = 0; inRow = 0; }
      const offset = new THREE.Vector3(x - cell.min.x, y - cell.max.y, 0);
      x += cell.max.x - cell.min.x + CELL_GAP;
      rowDepth = Math.max(rowDepth, cell.max.y - cell.min.y);
      inRow += 1;
      const group = new THREE.Group();
      group.position.copy(offset);
      group.name = r.robot;
      const sceneMat = new THREE.MeshStandardMaterial({ color: SCENE_COLOR, roughness: 0.8, metalness: 0.05 });
      const floorMat = new THREE.MeshStandardMaterial({ color: 0x2a3340, roughness: 1 });
      for (const s of model.scene) {
        const flat = s.geometry.type === 'box' && Math.min(...s.geometry.size) < 0.02;
        group.add(this.shapeMesh(s, flat ? floorMat : sceneMat));
      }
      const links = model.links.map((l, i) => {
        const lg = new THREE.Group();
        const mat = new THREE.MeshStandardMaterial({ color: LINK_COLORS[i % LINK_COLORS.length], roughness: 0.45, metalness: 0.25 });
        for (const s of l.shapes) lg.add(this.shapeMesh(s, mat));
        lg.userData.material = mat;
        lg.userData.color = mat.color.getHex();
        group.add(lg);
        return lg;
      });
      this.scene.add(group);
      this.robots.set(r.robot, { group, links, kind: r.kind, offset });
      const b = cell.clone();
      b.translate(offset);
      all.union(b);
    }
    this.frameBox(all);
  }

  frameBox(box) {
    if (box.isEmpty()) return;
    const c = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3()).length();
    this.controls.target.copy(c);
    this.camera.position.set(c.x + size * 0.45, c.y - size * 0.75, c.z + size * 0.55);
    this.camera.near = Math.max(size / 500, 0.01);
    this.camera.far = size * 20;
    this.camera.updateProjectionMatrix();
  }

  // Applies a frame's link poses ([{robot, links: [[x,y,z,qx,qy,qz,qw]], online, estop}]).
  update(robots) {
    for (const f of robots) {
      const r = this.robots.get(f.robot);
      if (!r) continue;
      f.links.forEach((p, i) => {
        const lg = r.links[i];
        if (!lg) return;
        lg.position.set(p[0], p[1], p[2]);
        lg.quaternion.set(p[3], p[4], p[5], p[6]);
        const color = f.estop ? 0xd6453d : (f.online ? lg.userData.color : 0x555b63);
        if (lg.userData.material.color.getHex() !== color) lg.userData.material.color.setHex(color);
      });
      this.frames += 1;
    }
  }

  // Keyboard focus for teleoperation.
  get element() { return this.renderer.domElement; }
}
