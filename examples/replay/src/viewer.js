// The replay page's viewer: reads the run data the page writer (examples/vhfmu/replay_page.py)
// put into <script id="run-data" type="application/json">, builds one three.js scene per run
// (the body from the URDF's visual shapes, the ground and its grid, the hand targets, the CoM
// and its admissible sphere, the sole corners' contact forces, and what interaction.js draws:
// interaction forces, hand orientation triads, a partner box) and replays the runs side by
// side or one at a time, on one canvas, with one camera that the mouse orbits, zooms and pans.
//
// World frame as the FMU's: x forward, y left, z up (the camera's up is +z).
import {
  AmbientLight, ArrowHelper, BoxGeometry, BufferGeometry, Color, CylinderGeometry,
  DirectionalLight, Float32BufferAttribute, Group, LineBasicMaterial, LineSegments, Mesh,
  MeshBasicMaterial, MeshLambertMaterial, PerspectiveCamera, PlaneGeometry, Scene, SphereGeometry,
  Vector3, WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

import {
  HandTriads, InteractionArrows, Partners, interactionReadout, overlay,
} from './interaction.js';
import { decodeRun, sampleIndex } from './run_data.js';

const BACKGROUND = 0xf4f5f7;
const GROUND_COLOUR = 0xdfe3e8;
const GROUND_HALF_SIZE = 10; // m
const GRID_STEP = 0.5; // m
const SPHERE_IDLE = 0x7f8c8d; // the admissible sphere while the constraint does not shrink
const SPHERE_ACTIVE = 0xe67e22; // ... and while it does (constraint.active)
const HAND_COLOURS = { lhand: 0x1f77b4, rhand: 0xd62728 };
const FORCE_COLOUR = 0x2ca02c;
const UP = new Vector3(0, 0, 1);

function shapeGeometry(shape) {
  if (shape.kind === 'sphere') return new SphereGeometry(shape.size[0], 24, 16);
  if (shape.kind === 'box') return new BoxGeometry(...shape.size);
  // three.js cylinders run along their y axis, URDF cylinders along z: turn y onto z.
  const geometry = new CylinderGeometry(shape.size[0], shape.size[0], shape.size[1], 24);
  geometry.rotateX(Math.PI / 2);
  return geometry;
}

// The body: one group per link (placed every frame), its visual shapes inside at their origins.
function buildBody(model) {
  const body = new Group();
  const links = model.links.map(() => new Group());
  links.forEach((g) => body.add(g));
  for (const shape of model.shapes) {
    const material = new MeshLambertMaterial({ color: new Color(...shape.colour) });
    const mesh = new Mesh(shapeGeometry(shape), material);
    mesh.position.set(...shape.position);
    mesh.quaternion.set(...shape.quaternion);
    links[shape.link].add(mesh);
  }
  return { body, links };
}

function buildGround() {
  const ground = new Group();
  const plane = new Mesh(new PlaneGeometry(2 * GROUND_HALF_SIZE, 2 * GROUND_HALF_SIZE),
    new MeshBasicMaterial({ color: GROUND_COLOUR }));
  plane.position.set(0, 0, -0.001); // under the grid lines
  ground.add(plane);
  ground.add(gridLines(GROUND_HALF_SIZE, GRID_STEP, 0x9aa3ad));
  ground.add(gridLines(GROUND_HALF_SIZE, 1.0, 0x5d6670, 0.0005)); // every metre, darker
  return ground;
}

// The grid in the plane z = 0 (raised by `lift` to lie over a finer grid): lines along x and y
// every `step` metres, each cut into segments one step long. (Not GridHelper: software
// renderers such as headless chromium's SwiftShader drop a line whose far end is behind the
// camera, and a long grid line crosses the camera's plane; short segments only lose the
// piece behind it.)
function gridLines(half, step, colour, lift = 0) {
  const n = Math.round(half / step);
  const positions = [];
  for (let a = -n; a <= n; a++) {
    for (let b = -n; b < n; b++) {
      positions.push(a * step, b * step, lift, a * step, (b + 1) * step, lift);
      positions.push(b * step, a * step, lift, (b + 1) * step, a * step, lift);
    }
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
  return new LineSegments(geometry, new LineBasicMaterial({ color: colour }));
}

function marker(radius, colour, opacity = 1) {
  return new Mesh(new SphereGeometry(radius, 16, 12),
    new MeshBasicMaterial({ color: colour, transparent: opacity < 1, opacity }));
}

// The CoM and its sphere (inside the trunk) and the contact forces (from the soles) are drawn
// as overlays (interaction.js): over the body, which would hide them.

// One run's scene and what moves in it.
class RunView {
  constructor(model, run) {
    this.run = run;
    this.scene = new Scene();
    this.scene.background = new Color(BACKGROUND);
    this.scene.add(new AmbientLight(0xffffff, 0.55));
    const sun = new DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, -4, 6);
    this.scene.add(sun);
    this.ground = buildGround();
    this.scene.add(this.ground);
    const { body, links } = buildBody(model);
    this.links = links;
    this.scene.add(body);

    this.targets = new Group();
    this.handTargets = {};
    for (const hand of ['lhand', 'rhand']) {
      this.handTargets[hand] = {
        original: marker(0.035, HAND_COLOURS[hand]),
        shrunk: marker(0.025, HAND_COLOURS[hand], 0.45),
      };
      this.targets.add(this.handTargets[hand].original, this.handTargets[hand].shrunk);
    }
    this.scene.add(this.targets);

    this.comGroup = new Group();
    this.com = marker(0.03, 0x111111);
    this.sphereMaterial = new MeshBasicMaterial({
      color: SPHERE_IDLE, transparent: true, opacity: 0.3, depthWrite: false,
    });
    this.sphere = new Mesh(new SphereGeometry(1, 32, 16), this.sphereMaterial);
    this.comGroup.add(overlay(this.sphere), overlay(this.com));
    this.scene.add(this.comGroup);

    this.forces = new Group();
    this.arrows = [];
    for (let c = 0; c < model.corners; c++) {
      const arrow = new ArrowHelper(UP, new Vector3(), 0.1, FORCE_COLOUR, 0.03, 0.02);
      this.arrows.push(overlay(arrow));
      this.forces.add(arrow);
    }
    this.scene.add(this.forces);
    this.metresPerNewton = model.forceScale / model.bodyWeight;

    this.model = model;
    this.interactionArrows = new InteractionArrows(model);
    this.handTriads = new HandTriads(model);
    this.partnerViews = new Partners(model, run);
    this.interaction = this.interactionArrows.group;
    this.orientations = this.handTriads.group;
    this.partners = this.partnerViews.group;
    this.scene.add(this.interaction, this.orientations, this.partners);
  }

  // Puts everything where it is at sample i.
  show(i) {
    const run = this.run;
    const nl = this.links.length;
    const pose = run.poses;
    for (let l = 0; l < nl; l++) {
      const k = (i * nl + l) * 7;
      this.links[l].position.set(pose[k], pose[k + 1], pose[k + 2]);
      this.links[l].quaternion.set(pose[k + 3], pose[k + 4], pose[k + 5], pose[k + 6]);
    }
    const s = run.series;
    for (const hand of ['lhand', 'rhand']) {
      setAt(this.handTargets[hand].original, s[`${hand}Target`], i);
      setAt(this.handTargets[hand].shrunk, s[`${hand}TargetConstrained`], i);
    }
    setAt(this.com, s.com, i);
    if (s.comTarget && s.radius) {
      setAt(this.sphere, s.comTarget, i);
      this.sphere.scale.setScalar(Math.max(s.radius[i], 1e-4));
      this.sphere.visible = true;
      const active = s.active ? s.active[i] > 0.5 : false;
      this.sphereMaterial.color.setHex(active ? SPHERE_ACTIVE : SPHERE_IDLE);
      this.sphereMaterial.opacity = active ? 0.45 : 0.25;
    } else {
      this.sphere.visible = false;
    }
    const nc = this.arrows.length;
    for (let c = 0; c < nc; c++) {
      const arrow = this.arrows[c];
      const fn = s.contactFn ? s.contactFn[i * nc + c] : 0;
      const length = fn * this.metresPerNewton;
      arrow.visible = length > 1e-3;
      if (arrow.visible) {
        const k = (i * nc + c) * 3;
        arrow.position.set(run.corners[k], run.corners[k + 1], run.corners[k + 2]);
        arrow.setLength(length, Math.min(0.04, 0.4 * length), Math.min(0.025, 0.25 * length));
      }
    }
    this.interactionArrows.show(run, i);
    this.handTriads.show(run, i);
    this.partnerViews.show(run, i);
  }
}

function setAt(object, series, i) {
  if (!series) {
    object.visible = false;
    return;
  }
  object.visible = true;
  object.position.set(series[3 * i], series[3 * i + 1], series[3 * i + 2]);
}

function formatNumber(x, digits) {
  return Number.isFinite(x) ? x.toFixed(digits) : 'n/a';
}

// The readout of one run at sample i (t, constraint.alpha, the hand forces, the interaction
// forces, the states).
function readoutText(run, i, model) {
  const s = run.series;
  const t = run.time[i];
  const ended = i === run.n - 1 && run.end < run.timelineEnd - 1e-6 ? ' (run ended)' : '';
  const lines = [`t = ${formatNumber(t, 2)} s${ended}`];
  lines.push(`constraint.alpha = ${s.alpha ? formatNumber(s.alpha[i], 3) : 'n/a'}` +
    (s.active && s.active[i] > 0.5 ? ' (active)' : ''));
  const force = (name) => (s[name] ? `${formatNumber(s[name][i], 1)} N` : 'n/a');
  lines.push(`hand force |F|: left ${force('lhandForce')}, right ${force('rhandForce')}`);
  const interaction = interactionReadout(run, i, model.frames, formatNumber);
  if (interaction) lines.push(interaction);
  if (s.fallen && s.fallen[i] > 0.5) lines.push('fallen');
  return lines;
}

// The check boxes of what no run carries (older CSVs: no interaction columns; no partner)
// are left out.
function hideUnusedToggles(model, runs) {
  const any = (has) => runs.some(has);
  const used = {
    'show-interaction': any((r) => model.frames.some((f) => r.series[`${f}Interaction`])),
    'show-orientations': any((r) => ['lhand', 'rhand'].some(
      (h) => r.series[`${h}TargetOrientation`])),
    'show-partners': any((r) => r.partners.length > 0),
  };
  for (const [id, shown] of Object.entries(used)) {
    document.getElementById(id).parentElement.hidden = !shown;
  }
}

function main() {
  const data = JSON.parse(document.getElementById('run-data').textContent);
  const runs = data.runs.map((r) => decodeRun(r, data.model));
  const timelineStart = Math.min(...runs.map((r) => r.time[0]));
  const timelineEnd = Math.max(...runs.map((r) => r.end));
  runs.forEach((r) => { r.timelineEnd = timelineEnd; });
  // The output interval (float32 times: rounded, so that the slider's steps reach the end).
  const step = Number(Math.min(...runs.map((r) => (r.n > 1 ? r.time[1] - r.time[0] : 0.01)))
    .toPrecision(6));

  const viewport = document.getElementById('viewport');
  const renderer = new WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setScissorTest(true);
  viewport.appendChild(renderer.domElement);

  const camera = new PerspectiveCamera(40, 1, 0.05, 100);
  camera.up.copy(UP);
  camera.position.set(...data.camera.position);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(...data.camera.target);
  controls.update();

  const views = runs.map((r) => new RunView(data.model, r));
  const labels = runs.map((r, k) => {
    const panel = document.createElement('div');
    panel.className = 'readout';
    panel.id = `readout-${k}`;
    viewport.appendChild(panel);
    return panel;
  });

  const ui = {
    play: document.getElementById('play'),
    slider: document.getElementById('time'),
    speed: document.getElementById('speed'),
    layout: document.getElementById('layout'),
    timeLabel: document.getElementById('time-label'),
  };
  ui.slider.min = String(timelineStart);
  ui.slider.max = String(timelineEnd);
  ui.slider.step = String(step);
  ui.slider.value = String(timelineStart);
  runs.forEach((r, k) => {
    const option = document.createElement('option');
    option.value = String(k);
    option.textContent = `${r.label} only`;
    ui.layout.appendChild(option);
  });
  for (const [id, key] of [['show-ground', 'ground'], ['show-targets', 'targets'],
    ['show-com', 'comGroup'], ['show-forces', 'forces'], ['show-interaction', 'interaction'],
    ['show-orientations', 'orientations'], ['show-partners', 'partners']]) {
    const box = document.getElementById(id);
    box.addEventListener('change', () => {
      views.forEach((v) => { v[key].visible = box.checked; });
      redraw();
    });
  }

  hideUnusedToggles(data.model, runs);

  let time = timelineStart;
  let playing = false;
  let last = null;
  // Drawn only when something changed (time, camera, layout, what is shown, the window).
  let stale = true;
  const redraw = () => { stale = true; };
  controls.addEventListener('change', redraw);
  ui.layout.addEventListener('change', redraw);
  window.addEventListener('resize', redraw);

  function visibleViews() {
    return ui.layout.value === 'both' ? views.map((v, k) => k) : [Number(ui.layout.value)];
  }

  function render() {
    const width = viewport.clientWidth;
    const height = viewport.clientHeight;
    renderer.setSize(width, height, false);
    renderer.domElement.style.width = `${width}px`;
    renderer.domElement.style.height = `${height}px`;
    const shown = visibleViews();
    const w = width / shown.length;
    camera.aspect = w / height;
    camera.updateProjectionMatrix();
    views.forEach((v, k) => { labels[k].style.display = shown.includes(k) ? '' : 'none'; });
    shown.forEach((k, slot) => {
      const view = views[k];
      const i = sampleIndex(view.run.time, time);
      view.show(i);
      renderer.setViewport(slot * w, 0, w, height);
      renderer.setScissor(slot * w, 0, w, height);
      renderer.render(view.scene, camera);
      const panel = labels[k];
      panel.style.left = `${slot * w + 8}px`;
      const lines = readoutText(view.run, i, data.model);
      panel.replaceChildren(...[view.run.label, ...lines].map((text, n) => {
        const line = document.createElement('div');
        line.textContent = text;
        if (n === 0) line.className = 'run-label';
        return line;
      }));
    });
    ui.timeLabel.textContent = `${time.toFixed(2)} / ${timelineEnd.toFixed(2)} s`;
  }

  function setPlaying(on) {
    playing = on;
    ui.play.textContent = on ? 'Pause' : 'Play';
    last = null;
  }

  ui.play.addEventListener('click', () => {
    if (!playing && time >= timelineEnd) time = timelineStart;
    setPlaying(!playing);
    redraw();
  });
  ui.slider.addEventListener('input', () => {
    time = Number(ui.slider.value);
    setPlaying(false);
    redraw();
  });

  // For the browser tests and the console: where world points appear, in CSS pixels from the
  // viewport's top left, in the panel of run k (null when that run is not shown).
  window.replayViewer = {
    project(points, k) {
      const shown = visibleViews();
      const slot = shown.indexOf(k);
      if (slot < 0) return null;
      const w = viewport.clientWidth / shown.length;
      return points.map((point) => {
        const ndc = new Vector3(...point).project(camera);
        return [slot * w + ((ndc.x + 1) / 2) * w, ((1 - ndc.y) / 2) * viewport.clientHeight];
      });
    },
  };

  function frame(now) {
    if (playing) {
      if (last !== null) {
        time = Math.min(timelineEnd, time + ((now - last) / 1000) * Number(ui.speed.value));
        ui.slider.value = String(time);
        if (time >= timelineEnd) setPlaying(false);
        stale = true;
      }
      last = now;
    }
    controls.update(); // fires 'change' while the camera still moves (damping)
    if (stale) {
      stale = false;
      render();
    }
    if (document.body.dataset.ready !== '1') document.body.dataset.ready = '1';
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
}

main();
