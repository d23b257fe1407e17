// The 3D view: every shown robot's links (from the kind's URDF geometry, posed by the twin's
// FK) in its cell (the kind's scene objects). World frame: z up, metres. A link's meshes are
// the model folder's STL, OBJ or COLLADA files (three's loaders, by the file's extension as
// /meshes/ serves their media type).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { ColladaLoader } from 'three/addons/loaders/ColladaLoader.js';

const BACKGROUND = 0x1b2330;
const LINK_COLORS = [0xe8a33d, 0xc9ccd1, 0x5b8def, 0xc9ccd1, 0xe8a33d, 0x8fd694, 0xc9ccd1, 0xe8a33d, 0x9aa4b1, 0xd0d4da, 0xe8a33d];
const SCENE_COLOR = 0x6f7c8c;
const CELL_GAP = 1.5;

// A mesh file's format by its extension, as /meshes/ gives its media type: .dae
// model/vnd.collada+xml, .obj model/obj, anything else model/stl.
export function meshFormat(path) {
  const dot = path.lastIndexOf('.');
  const ext = dot < 0 ? '' : path.slice(dot + 1).toLowerCase();
  return ext === 'dae' ? 'collada' : ext === 'obj' ? 'obj' : 'stl';
}

// A fetched mesh file, parsed once: {format, geometry} (STL) or {format, object} (OBJ, COLLADA).
function parseMesh(format, body, url) {
  if (format === 'stl') {
    const geometry = new STLLoader().parse(body);
    geometry.computeVertexNormals();
    return { format, geometry };
  }
  if (format === 'obj') return { format, object: new OBJLoader().parse(body) };
  // ColladaLoader gives the file in three's y-up convention: it scales the scene by the file's
  // <unit> and turns a Z_UP file by -90 deg about x. This view is z-up, so +90 deg about x
  // turns three's y-up back: the file's up axis is the link frame's z (a Z_UP file's vertices
  // are the link frame's, as the URDF means them), its unit metres.
  const dae = new ColladaLoader().parse(body, url.slice(0, url.lastIndexOf('/') + 1));
  if (!dae || !dae.scene) throw new Error('not a COLLADA document');
  // Only the geometry: a file's own lights and cameras stay out of the view.
  const strip = [];
  dae.scene.traverse(o => { if (o.isLight || o.isCamera) strip.push(o); });
  for (const o of strip) o.removeFromParent();
  const object = new THREE.Group();
  object.rotation.x = Math.PI / 2;
  object.add(dae.scene);
  return { format, object };
}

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
    this.meshes = new Map();   // url -> Promise<parsed mesh> (parseMesh)
    // robot -> {group, links, kind, offset, meshes: {requested, loaded: {stl, obj, collada}, failed}}
    this.robots = new Map();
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

  // The parsed mesh file at /meshes/<path>, fetched and parsed once for every robot.
  mesh(path) {
    const url = `/meshes/${path}`;
    if (!this.meshes.has(url)) {
      const format = meshFormat(path);
      this.meshes.set(url, fetch(url).then(r => {
        if (!r.ok) throw new Error(`HTTP ${r.status}`);
        return format === 'stl' ? r.arrayBuffer() : r.text();
      }).then(body => parseMesh(format, body, url)));
    }
    return this.meshes.get(url);
  }

  // A drawable copy of a parsed mesh. STL and OBJ (the page does not load an OBJ's .mtl) take
  // the link's material; a COLLADA file keeps its own materials and colours unless the URDF
  // gives the visual a material (`shape.rgba`), and those meshes are listed in `owner.own` so
  // that update() can show the robot's state (offline, e-stop) on them too.
  meshObject(parsed, shape, material, owner) {
    if (parsed.format === 'stl') return new THREE.Mesh(parsed.geometry, material);
    const object = parsed.object.clone(true);
    const keep = parsed.format === 'collada' && !shape.rgba;
    object.traverse(o => {
      if (!o.isMesh) return;
      if (!keep) { o.material = material; return; }
      o.userData.ownMaterial = o.material;
      if (owner.tinted) o.material = owner.material;
      owner.own.push(o);
    });
    return object;
  }

  // A shape of a link or of the cell. `owner` is the link's {material, tinted, own} (own-
  // material meshes), `stats` the robot's mesh counts.
  shapeMesh(shape, material, owner, stats) {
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
      // A mesh that does not load is left out (the link draws its other shapes), logged.
      stats.requested += 1;
      this.mesh(g.path).then(parsed => {
        // The URDF's scale, in the visual's frame, on the file as its loader gives it: a group
        // of its own (on the COLLADA object itself it would act before the object's axis turn,
        // in three's y-up frame).
        const scaled = new THREE.Group();
        scaled.scale.set(...g.scale);
        scaled.add(this.meshObject(parsed, shape, material, owner));
        holder.add(scaled);
        stats.loaded[parsed.format] += 1;
      }).catch(e => {
        stats.failed.push(g.path);
        console.error(`3D view: mesh ${g.path} (${meshFormat(g.path)}) not drawn: ${e && e.message ? e.message : e}`);
      });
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
      const meshes = { requested: 0, loaded: { stl: 0, obj: 0, collada: 0 }, failed: [] };
      const sceneMat = new THREE.MeshStandardMaterial({ color: SCENE_COLOR, roughness: 0.8, metalness: 0.05 });
      const floorMat = new THREE.MeshStandardMaterial({ color: 0x2a3340, roughness: 1 });
      for (const s of model.scene) {
        const flat = s.geometry.type === 'box' && Math.min(...s.geometry.size) < 0.02;
        const mat = flat ? floorMat : sceneMat;
        group.add(this.shapeMesh(s, mat, { material: mat, tinted: false, own: [] }, meshes));
      }
      const links = model.links.map((l, i) => {
        const lg = new THREE.Group();
        lg.name = l.name;
        const mat = new THREE.MeshStandardMaterial({ color: LINK_COLORS[i % LINK_COLORS.length], roughness: 0.45, metalness: 0.25 });
        const owner = { material: mat, tinted: false, own: [] };
        for (const s of l.shapes) lg.add(this.shapeMesh(s, mat, owner, meshes));
        lg.userData.material = mat;
        lg.userData.color = mat.color.getHex();
        lg.userData.owner = owner;
        group.add(lg);
        return lg;
      });
      this.scene.add(group);
      this.robots.set(r.robot, { group, links, kind: r.kind, offset, meshes });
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
        // Meshes with their own materials wear the link's state colour while it is not normal.
        const owner = lg.userData.owner, tinted = color !== lg.userData.color;
        if (owner.tinted !== tinted) {
          owner.tinted = tinted;
          for (const m of owner.own) m.material = tinted ? owner.material : m.userData.ownMaterial;
        }
      });
      this.frames += 1;
    }
  }

  // What is drawn of `robot` (for the browser test and the curious operator): its mesh counts
  // and, per link, its three.js meshes, triangles, how many keep their file's own materials
  // (and how many of those wear the state colour now) and their bounding box in the link
  // frame ([min, max], m), or null when it is not shown.
  describe(robot) {
    const r = this.robots.get(robot);
    if (!r) return null;
    r.group.updateMatrixWorld(true);
    const v = new THREE.Vector3(), toLink = new THREE.Matrix4(), m = new THREE.Matrix4();
    const links = r.links.map(lg => {
      toLink.copy(lg.matrixWorld).invert();
      const box = new THREE.Box3();
      let meshes = 0, triangles = 0, own = 0, stateColoured = 0;
      lg.traverse(o => {
        if (!o.isMesh) return;
        meshes += 1;
        if (o.userData.ownMaterial) own += 1;
        if (o.userData.ownMaterial && o.material !== o.userData.ownMaterial) stateColoured += 1;
        const pos = o.geometry.attributes.position;
        triangles += (o.geometry.index ? o.geometry.index.count : pos.count) / 3;
        m.multiplyMatrices(toLink, o.matrixWorld);
        for (let i = 0; i < pos.count; i++) box.expandByPoint(v.fromBufferAttribute(pos, i).applyMatrix4(m));
      });
      return { name: lg.name, meshes, triangles, own_materials: own, state_coloured: stateColoured,
        box: box.isEmpty() ? null : [box.min.toArray(), box.max.toArray()] };
    });
    return { kind: r.kind, in_scene: r.group.parent === this.scene, meshes: JSON.parse(JSON.stringify(r.meshes)), links };
  }

  // Keyboard focus for teleoperation.
  get element() { return this.renderer.domElement; }
}
