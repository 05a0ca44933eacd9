// The interactive web manual (issue 19): the model from the export's glTF, one instanced mesh
// per geometry, and the steps of manual-data.js with their motions, guides, titles, notes and
// parts. Bundled with three.js into one classic script at build time, because module scripts
// and fetch() are refused on file:// pages; the data comes as globals from classic scripts too.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const kMotionSeconds = 1.2;
const kGuideColour = 0xe8590c;
const kEdgeAngle = 35;  // degrees between faces that make a drawn edge
const kFade = 0.55;     // how far the parts a step does not move fade towards the backdrop
const kBackdrop = 0xf4f5f7;

// Feature edges drawn per instance from the instanced mesh's own matrices (three.js has no
// instanced lines): one draw per geometry for the lines as for the surfaces.
const edgeMaterial = new THREE.ShaderMaterial({
  vertexShader: `attribute mat4 partMatrix;
    void main() { gl_Position = projectionMatrix * viewMatrix * partMatrix * vec4(position, 1.0); }`,
  fragmentShader: 'void main() { gl_FragColor = vec4(0.17, 0.19, 0.24, 1.0); }',
});

function instancedEdges(mesh) {
  const edges = new THREE.EdgesGeometry(mesh.geometry, kEdgeAngle);
  const lines = new THREE.InstancedBufferGeometry();
  lines.setAttribute('position', edges.getAttribute('position'));
  lines.setAttribute('partMatrix', mesh.instanceMatrix);
  lines.instanceCount = mesh.count;
  const segments = new THREE.LineSegments(lines, edgeMaterial);
  segments.frustumCulled = false;
  return segments;
}

const data = window.unboltManualData;
const strings = data.strings;

function decodeBase64(text) {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes.buffer;
}

// "present" masks: hex digits, part 4k+b in bit b of digit k.
function maskHas(mask, part) {
  const digit = parseInt(mask[part >> 2] || '0', 16);
  return (digit >> (part & 3)) & 1;
}

function vector(a) {
  return new THREE.Vector3(a[0], a[1], a[2]);
}

// The offset at t ∈ [0, 1] of a step, by arc length along its path (as PresentedStep::offsetAt).
function offsetAt(path, t) {
  if (path.length === 0) return new THREE.Vector3();
  const points = path.map(vector);
  let total = 0;
  for (let i = 1; i < points.length; ++i) total += points[i].distanceTo(points[i - 1]);
  if (total === 0) return points[0];
  let left = Math.min(Math.max(t, 0), 1) * total;
  for (let i = 1; i < points.length; ++i) {
    const length = points[i].distanceTo(points[i - 1]);
    if (left <= length && length > 0) return points[i - 1].clone().lerp(points[i], left / length);
    left -= length;
  }
  return points[points.length - 1];
}

// Each part as one instance of its geometry's instanced mesh.
class PartInstances {
  constructor(scene, gltfScene) {
    this.meshes = [];
    this.slots = [];  // per part: { mesh, index, base }
    const byGeometry = new Map();
    gltfScene.updateMatrixWorld(true);
    gltfScene.traverse((object) => {
      if (!object.isMesh || object.userData.unboltPart === undefined) return;
      if (!byGeometry.has(object.geometry)) byGeometry.set(object.geometry, []);
      byGeometry.get(object.geometry).push(object);
    });
    // Pushed back a little so that the edges on its surface win the depth test.
    const material = new THREE.MeshStandardMaterial({
      flatShading: true, metalness: 0.1, roughness: 0.65, polygonOffset: true, polygonOffsetFactor: 1,
      polygonOffsetUnits: 1,
    });
    for (const [geometry, parts] of byGeometry) {
      const mesh = new THREE.InstancedMesh(geometry, material, parts.length);
      mesh.name = geometry.name;
      parts.forEach((object, index) => {
        mesh.setMatrixAt(index, object.matrixWorld);
        mesh.setColorAt(index, object.material.color);
        this.slots[object.userData.unboltPart] = {
          mesh, index, base: object.matrixWorld.clone(), colour: object.material.color.clone(),
        };
      });
      mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
      mesh.frustumCulled = false;  // instances move out of the geometry's own bounds
      scene.add(mesh, instancedEdges(mesh));
      this.meshes.push(mesh);
    }
    this.offsets = this.slots.map(() => new THREE.Vector3());
    this.present = this.slots.map(() => true);
  }

  // The step's parts in their colours, the others faded so that the eye goes to what moves.
  emphasise(moving) {
    const backdrop = new THREE.Color(kBackdrop);
    this.slots.forEach((slot, part) => {
      const colour = moving.has(part) ? slot.colour : slot.colour.clone().lerp(backdrop, kFade);
      slot.mesh.setColorAt(slot.index, colour);
      slot.mesh.instanceColor.needsUpdate = true;
    });
  }

  setPose(part, present, offset) {
    const slot = this.slots[part];
    if (!slot) return;
    this.present[part] = present;
    this.offsets[part].copy(offset);
    const matrix = present ? new THREE.Matrix4().makeTranslation(offset).multiply(slot.base)
                           : new THREE.Matrix4().makeScale(0, 0, 0);
    slot.mesh.setMatrixAt(slot.index, matrix);
    slot.mesh.instanceMatrix.needsUpdate = true;
  }
}

// How far a box of half-size `half` reaches along the unit vector `direction`.
function reach(half, direction) {
  return Math.abs(direction.x) * half.x + Math.abs(direction.y) * half.y + Math.abs(direction.z) * half.z;
}

// The polyline without `start` of its length at the beginning and `end` at the end.
function trimmed(points, start, end) {
  const lengths = points.slice(1).map((p, i) => p.distanceTo(points[i]));
  const total = lengths.reduce((a, b) => a + b, 0);
  const from = start, to = total - end;
  const out = [];
  let along = 0;
  for (let i = 0; i < lengths.length; ++i) {
    const a = along, b = along + lengths[i];
    const at = (s) => points[i].clone().lerp(points[i + 1], lengths[i] > 0 ? (s - a) / lengths[i] : 0);
    if (b > from && a < to) {
      if (out.length === 0) out.push(at(Math.max(a, from)));
      out.push(at(Math.min(b, to)));
    }
    along = b;
  }
  return out;
}

// The guide of a step: dashes along its anchor's path and an arrowhead where it ends, both kept
// clear of the moving unit at either end (as far as its box reaches along the path).
function guideFor(step, size) {
  const group = new THREE.Group();
  // Drawn over the model: a guide into a hole or behind a part must still be seen.
  const material = new THREE.MeshBasicMaterial({ color: kGuideColour, depthTest: false });
  const radius = size * 0.004;
  const path = step.path.map((p) => vector(p).add(vector(step.anchor)));
  if (path.length < 2) return group;
  const half = vector(step.bounds.max).sub(vector(step.bounds.min)).multiplyScalar(0.5);
  const total = path.slice(1).reduce((sum, p, i) => sum + p.distanceTo(path[i]), 0);
  const first = path[1].clone().sub(path[0]).normalize();
  const last = path[path.length - 1].clone().sub(path[path.length - 2]).normalize();
  // Clear of the unit, but never less than a third of the path is left to draw.
  const clearance = Math.min(reach(half, first) + radius * 4, total / 3);
  const points = trimmed(path, clearance, Math.min(reach(half, last) + radius * 4, total / 3));
  const dash = size * 0.025, gap = size * 0.015;
  for (let i = 1; i < points.length; ++i) {
    const from = points[i - 1], to = points[i];
    const length = from.distanceTo(to);
    const direction = to.clone().sub(from).normalize();
    const final = i === points.length - 1;
    const usable = final ? Math.max(length - radius * 10, 0) : length;
    for (let s = 0; s < usable; s += dash + gap) {
      const piece = Math.min(dash, usable - s);
      const cylinder = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, piece, 10), material);
      cylinder.position.copy(from).addScaledVector(direction, s + piece / 2);
      cylinder.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), direction);
      cylinder.renderOrder = 1;
      group.add(cylinder);
    }
    if (final && length > 0) {
      const head = new THREE.Mesh(new THREE.ConeGeometry(radius * 3.2, radius * 10, 20), material);
      head.position.copy(to).addScaledVector(direction, -radius * 5);
      head.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), direction);
      head.renderOrder = 1;
      group.add(head);
    }
  }
  return group;
}

function element(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

class Manual {
  constructor(viewport) {
    this.viewport = viewport;
    this.order = data.initialOrder in data.orders ? data.initialOrder : 'disassembly';
    this.index = 0;
    this.animation = null;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setClearColor(kBackdrop);
    viewport.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8f96, 2.0));
    this.light = new THREE.DirectionalLight(0xffffff, 1.6);
    this.scene.add(this.light);
    this.scene.add(this.light.target);
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
    this.camera.up.copy(vector(data.up));
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.render());
    // Once the reader has turned the model, a resize keeps their view.
    this.controls.addEventListener('start', () => { this.userMoved = true; });
    this.guide = null;
    // The author's callouts over the picture: leader lines in an SVG, labels as HTML.
    this.calloutLines = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
    this.calloutLines.setAttribute('class', 'callout-lines');
    this.calloutLabels = element('div', 'callout-labels');
    viewport.append(this.calloutLines, this.calloutLabels);
    this.callouts = [];
    new ResizeObserver(() => this.resize()).observe(viewport);
  }

  async load() {
    const gltf = await new GLTFLoader().parseAsync(decodeBase64(window.unboltManualModel), '');
    this.parts = new PartInstances(this.scene, gltf.scene);
    this.frame();
    this.buildPage();
    this.goTo(0, { animate: false });
  }

  steps() {
    return data.orders[this.order].steps;
  }

  // A three-quarter view of the assembled model: the parts moved away stay near it (the
  // presentation separates them only until they clear the rest), and the reader can zoom out.
  frame() {
    this.box = new THREE.Box3(vector(data.bounds.min), vector(data.bounds.max));
    this.size = this.box.getSize(new THREE.Vector3()).length();
    const up = vector(data.up);
    const side = Math.abs(up.z) > 0.5 ? new THREE.Vector3(1, -1, 0) : new THREE.Vector3(1, 0, 1);
    this.viewDirection = side.normalize().addScaledVector(up, 0.7).normalize();
    this.fit();
  }

  // The camera along viewDirection, as close as lets every corner of the box into the picture.
  fit() {
    const centre = this.box.getCenter(new THREE.Vector3());
    const forward = this.viewDirection.clone();
    const right = this.camera.up.clone().cross(forward).normalize();
    const up = forward.clone().cross(right);
    const tanV = Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2));
    const tanH = tanV * this.camera.aspect;
    let distance = 0;
    for (let corner = 0; corner < 8; ++corner) {
      const p = new THREE.Vector3(corner & 1 ? this.box.max.x : this.box.min.x, corner & 2 ? this.box.max.y : this.box.min.y,
                                  corner & 4 ? this.box.max.z : this.box.min.z).sub(centre);
      const towards = p.dot(forward);
      distance = Math.max(distance, towards + Math.abs(p.dot(right)) / tanH, towards + Math.abs(p.dot(up)) / tanV);
    }
    distance *= 1.25;
    this.camera.position.copy(centre).addScaledVector(forward, distance);
    this.camera.near = distance / 100;
    this.camera.far = distance * 10;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(centre);
    this.controls.update();
    const light = vector(data.up).multiplyScalar(distance).addScaledVector(right, -0.4 * distance);
    this.light.position.copy(this.camera.position).add(light);
    this.light.target.position.copy(centre);
  }

  // A step the author saved a view for is shown from it (as on its page); the next step
  // without one goes back to the whole model.
  viewStep(step) {
    if (step.camera) {
      const c = step.camera;
      const pivot = vector(c.pivot);
      this.camera.up.copy(vector(c.up));
      this.camera.fov = c.fov;
      this.camera.position.copy(pivot).addScaledVector(vector(c.back).normalize(), c.distance);
      this.camera.near = c.distance / 100;
      this.camera.far = c.distance * 10 + this.size;
      this.camera.updateProjectionMatrix();
      this.controls.target.copy(pivot);
      this.controls.update();
      this.stepCamera = true;
    } else if (this.stepCamera) {
      this.stepCamera = false;
      this.camera.up.copy(vector(data.up));
      this.camera.fov = 35;
      this.fit();
    }
  }

  resize() {
    const { clientWidth: width, clientHeight: height } = this.viewport;
    if (width === 0 || height === 0) return;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    if (this.box && !this.userMoved && !this.stepCamera) this.fit();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    this.placeCallouts();
  }

  // One leader, dot and label per callout of the step, built when the step is shown.
  buildCallouts(step) {
    this.calloutLines.replaceChildren();
    this.calloutLabels.replaceChildren();
    this.callouts = (step.callouts || []).map((callout) => {
      const svg = 'http://www.w3.org/2000/svg';
      const line = document.createElementNS(svg, 'line');
      const dot = document.createElementNS(svg, 'circle');
      dot.setAttribute('r', '3');
      this.calloutLines.append(line, dot);
      const label = element('div', 'callout', callout.text);
      this.calloutLabels.append(label);
      return { callout, line, dot, label };
    });
  }

  // As on the printed pages: the anchor is the centre of the part's bounds (moved with the
  // part), the label sits offset from it by fractions of the picture's height.
  placeCallouts() {
    const { clientWidth: width, clientHeight: height } = this.viewport;
    for (const { callout, line, dot, label } of this.callouts) {
      const anchor = vector(callout.anchor);
      if (this.movingParts && this.movingParts.has(callout.part)) anchor.add(this.movingOffset);
      const ndc = anchor.project(this.camera);
      const visible = ndc.z < 1 && this.parts.present[callout.part] !== false;
      for (const node of [line, dot, label]) node.style.display = visible ? '' : 'none';
      if (!visible) continue;
      const x = (ndc.x + 1) / 2 * width, y = (1 - ndc.y) / 2 * height;
      const lx = x + callout.offset[0] * height, ly = y + callout.offset[1] * height;
      line.setAttribute('x1', x); line.setAttribute('y1', y);
      line.setAttribute('x2', lx); line.setAttribute('y2', ly);
      dot.setAttribute('cx', x); dot.setAttribute('cy', y);
      label.style.left = `${lx}px`;
      label.style.top = `${ly}px`;
    }
  }

  buildPage() {
    document.getElementById('manual-title').textContent = data.title;
    document.title = data.title;
    for (const button of document.querySelectorAll('[data-order]')) {
      button.textContent = strings[button.dataset.order];
      button.addEventListener('click', () => this.setOrder(button.dataset.order));
    }
    document.getElementById('previous').textContent = strings.previous;
    document.getElementById('next').textContent = strings.next;
    document.getElementById('replay').title = strings.replay;
    document.getElementById('replay').setAttribute('aria-label', strings.replay);
    document.getElementById('steps-heading').textContent = strings.steps;
    document.getElementById('previous').addEventListener('click', () => this.goTo(this.index - 1));
    document.getElementById('next').addEventListener('click', () => this.goTo(this.index + 1));
    document.getElementById('replay').addEventListener('click', () => this.goTo(this.index));
    window.addEventListener('keydown', (event) => {
      if (event.key === 'ArrowRight' || event.key === 'ArrowDown') this.goTo(this.index + 1);
      else if (event.key === 'ArrowLeft' || event.key === 'ArrowUp') this.goTo(this.index - 1);
      else return;
      event.preventDefault();
    });
    this.fillStepList();
  }

  fillStepList() {
    const list = document.getElementById('step-list');
    list.replaceChildren();
    this.steps().forEach((step, i) => {
      const item = element('li');
      const button = element('button', 'step-entry');
      button.append(element('span', 'step-number', String(step.number)), element('span', 'step-name', step.title));
      button.addEventListener('click', () => this.goTo(i));
      item.append(button);
      list.append(item);
    });
    for (const button of document.querySelectorAll('[data-order]'))
      button.setAttribute('aria-pressed', String(button.dataset.order === this.order));
  }

  setOrder(order) {
    if (!(order in data.orders) || order === this.order) return;
    this.order = order;
    this.fillStepList();
    this.goTo(0, { animate: false });
  }

  // Shows step `index`: its parts move along their path (animated unless told otherwise).
  goTo(index, { animate = true } = {}) {
    const steps = this.steps();
    if (steps.length === 0) {
      this.showEmpty();
      return;
    }
    this.index = Math.min(Math.max(index, 0), steps.length - 1);
    const step = steps[this.index];
    this.showStep(step);
    if (this.guide) this.removeGuide();
    this.guide = guideFor(step, this.size);
    this.scene.add(this.guide);
    this.parts.emphasise(new Set(step.parts));
    this.buildCallouts(step);
    this.viewStep(step);
    this.animation = animate ? { step, start: performance.now() } : null;
    this.pose(step, animate ? 0 : 1);
    if (animate) requestAnimationFrame((now) => this.tick(now));
  }

  removeGuide() {
    this.scene.remove(this.guide);
    this.guide.traverse((object) => {
      if (!object.isMesh) return;
      object.geometry.dispose();
      object.material.dispose();
    });
  }

  tick(now) {
    if (!this.animation) return;
    const t = Math.min((now - this.animation.start) / (kMotionSeconds * 1000), 1);
    this.pose(this.animation.step, t < 1 ? 0.5 - 0.5 * Math.cos(Math.PI * t) : 1);
    if (t < 1) requestAnimationFrame((later) => this.tick(later));
    else this.animation = null;
  }

  pose(step, t) {
    const moving = new Set(step.parts);
    const offset = offsetAt(step.path, t);
    this.movingParts = moving;
    this.movingOffset = offset;
    const still = new THREE.Vector3();
    this.parts.slots.forEach((slot, part) => {
      if (moving.has(part)) this.parts.setPose(part, true, offset);
      else this.parts.setPose(part, maskHas(step.present, part) === 1, still);
    });
    this.render();
  }

  showStep(step) {
    const count = this.steps().length;
    document.getElementById('step-counter').textContent =
      strings.stepOf.replace('%1', step.number).replace('%2', count);
    document.getElementById('step-title').textContent = step.title;
    const notes = document.getElementById('step-notes');
    notes.textContent = step.notes;
    notes.hidden = !step.notes;
    const tools = document.getElementById('step-tools');
    tools.replaceChildren(...step.tools.map((tool) => {
      const item = element('li', 'tool');
      const icon = element('img');
      icon.src = `tools/${tool.id}.svg`;
      icon.alt = '';
      item.append(icon, element('span', '', tool.label));
      return item;
    }));
    tools.hidden = step.tools.length === 0;
    document.getElementById('parts-heading').textContent = strings.parts;
    const parts = document.getElementById('step-parts');
    parts.replaceChildren(...step.partsList.map((entry) => {
      const row = element('tr');
      row.append(element('td', 'count', `${entry.count} ×`), element('td', 'name', entry.name));
      return row;
    }));
    document.getElementById('previous').disabled = this.index === 0;
    document.getElementById('next').disabled = this.index === count - 1;
    document.querySelectorAll('#step-list .step-entry').forEach((button, i) => {
      button.classList.toggle('current', i === this.index);
      if (i === this.index) {
        button.setAttribute('aria-current', 'step');
        button.scrollIntoView({ block: 'nearest', inline: 'nearest' });
      } else {
        button.removeAttribute('aria-current');
      }
    });
  }

  showEmpty() {
    document.getElementById('step-counter').textContent = '';
    document.getElementById('step-title').textContent = strings.noSteps;
    this.render();
  }

  drawCalls() {
    this.render();
    return this.renderer.info.render.calls;
  }
}

// What the browser test asks of the page (tests/web).
function testHook(manual) {
  return {
    ready: true,
    stepCount: () => manual.steps().length,
    currentStep: () => manual.index,
    order: () => manual.order,
    setOrder: (order) => manual.setOrder(order),
    goTo: (index, animate = false) => manual.goTo(index, { animate }),
    animating: () => manual.animation !== null,
    step: (index) => manual.steps()[index],
    partState: (part) => ({ present: manual.parts.present[part], offset: manual.parts.offsets[part].toArray() }),
    instancedMeshes: () => manual.parts.meshes.length,
    cameraPosition: () => manual.camera.position.toArray(),
    callouts: () => manual.callouts.filter(({ label }) => label.style.display !== 'none')
      .map(({ label }) => ({ text: label.textContent, left: parseFloat(label.style.left), top: parseFloat(label.style.top) })),
    guidePieces: () => (manual.guide ? manual.guide.children.length : 0),
    modelDrawCalls: () => {
      const guide = manual.guide;
      if (guide) guide.visible = false;
      const calls = manual.drawCalls();
      if (guide) guide.visible = true;
      manual.render();
      return calls;
    },
  };
}

const manual = new Manual(document.getElementById('viewport'));
manual.load().then(() => {
  window.unboltManual = testHook(manual);
}, (error) => {
  document.getElementById('step-title').textContent = String(error);
  console.error(error);
});
