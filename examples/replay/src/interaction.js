// What the replay page draws of the body's interaction with a partner: the interaction forces
// at the hands and the pelvis (arrows), the hands' orientation targets and the hands'
// orientations (triads), and a partner box with lines from the hands to it (the grips).
// All from the run data (examples/vhfmu/replay_interaction.py computes it); a run without
// these series draws none of them.
import {
  ArrowHelper, BoxGeometry, BufferGeometry, Color, CylinderGeometry, EdgesGeometry,
  Float32BufferAttribute, Group, LineBasicMaterial, LineSegments, Mesh, MeshBasicMaterial,
  MeshLambertMaterial, Vector3,
} from 'three';

export const INTERACTION_COLOUR = 0xd62dd6; // magenta: apart from the green contact arrows
export const BOX_COLOUR = 0xc8a165; // cardboard tan
const BOX_EDGE_COLOUR = 0x6b4f2a;
const GRIP_COLOUR = 0x6b4f2a;
const AXIS_COLOURS = [0xe41a1c, 0x2ca02c, 0x1f5fd6]; // x red, y green, z blue
const TARGET_TRIAD = { length: 0.12, radius: 0.005, opacity: 1 };
const HAND_TRIAD = { length: 0.07, radius: 0.0035, opacity: 0.55 };
const HANDS = ['lhand', 'rhand'];
const X = new Vector3(1, 0, 0);

// Drawn over the body, which would hide it (a hand's frame is inside its sphere, the pelvis
// inside the trunk): no depth test, after everything else.
export function overlay(object) {
  object.traverse((o) => {
    if (o.material) {
      o.material.depthTest = false;
      o.material.depthWrite = false;
      o.material.transparent = true;
    }
    o.renderOrder = 10;
  });
  return object;
}

// Three axes from the origin, thin cylinders (lines are one pixel wide in WebGL).
function triad({ length, radius, opacity }) {
  const group = new Group();
  AXIS_COLOURS.forEach((colour, axis) => {
    const geometry = new CylinderGeometry(radius, radius, length, 8);
    geometry.translate(0, length / 2, 0); // three.js cylinders run along y, from the origin
    if (axis === 0) geometry.rotateZ(-Math.PI / 2);
    if (axis === 2) geometry.rotateX(Math.PI / 2);
    group.add(new Mesh(geometry, new MeshBasicMaterial({ color: colour, opacity })));
  });
  return overlay(group);
}

function setPose(object, array, k) {
  object.position.set(array[k], array[k + 1], array[k + 2]);
  object.quaternion.set(array[k + 3], array[k + 4], array[k + 5], array[k + 6]);
}

// The interaction force arrows, one per frame of the ports (model.frames).
export class InteractionArrows {
  constructor(model) {
    this.group = new Group();
    this.frames = model.frames;
    this.metresPerNewton = model.interactionForceScale / model.bodyWeight;
    this.threshold = model.interactionForceThreshold;
    this.arrows = this.frames.map(() => {
      const arrow = overlay(new ArrowHelper(X, new Vector3(), 0.1, INTERACTION_COLOUR, 0.04, 0.03));
      this.group.add(arrow);
      return arrow;
    });
    this.direction = new Vector3();
  }

  show(run, i) {
    const nf = this.frames.length;
    this.frames.forEach((name, f) => {
      const arrow = this.arrows[f];
      const force = run.series[`${name}Interaction`];
      const d = this.direction;
      if (force) d.set(force[3 * i], force[3 * i + 1], force[3 * i + 2]);
      const magnitude = force ? d.length() : 0;
      arrow.visible = magnitude >= this.threshold;
      if (!arrow.visible) return;
      const k = (i * nf + f) * 7;
      arrow.position.set(run.frames[k], run.frames[k + 1], run.frames[k + 2]);
      arrow.setDirection(d.divideScalar(magnitude));
      const length = magnitude * this.metresPerNewton;
      arrow.setLength(length, Math.min(0.05, 0.4 * length), Math.min(0.03, 0.25 * length));
    });
  }
}

// Per hand: a triad at its target (as the constraint shrank it, if the run has that, since the
// hand is driven there) oriented as its orientation target, and a shorter one at the hand.
export class HandTriads {
  constructor(model) {
    this.group = new Group();
    this.handFrame = Object.fromEntries(HANDS.map((h) => [h, model.frames.indexOf(h)]));
    this.nf = model.frames.length;
    this.triads = Object.fromEntries(HANDS.map((h) => {
      const pair = { target: triad(TARGET_TRIAD), hand: triad(HAND_TRIAD) };
      this.group.add(pair.target, pair.hand);
      return [h, pair];
    }));
  }

  show(run, i) {
    const s = run.series;
    for (const hand of HANDS) {
      const { target, hand: current } = this.triads[hand];
      const orientation = s[`${hand}TargetOrientation`];
      const position = s[`${hand}TargetConstrained`] || s[`${hand}Target`];
      target.visible = Boolean(orientation && position);
      current.visible = Boolean(orientation);
      if (!orientation) continue;
      setPose(current, run.frames, (i * this.nf + this.handFrame[hand]) * 7);
      if (!position) continue;
      target.position.set(position[3 * i], position[3 * i + 1], position[3 * i + 2]);
      target.quaternion.set(orientation[4 * i], orientation[4 * i + 1], orientation[4 * i + 2],
        orientation[4 * i + 3]);
    }
  }
}

// A partner box: semi-transparent, its edges darker, and the grips.
class BoxView {
  constructor(partner, model) {
    this.partner = partner;
    this.nf = model.frames.length;
    this.handFrames = HANDS.map((h) => model.frames.indexOf(h));
    this.group = new Group();
    this.box = new Group();
    const geometry = new BoxGeometry(...partner.size);
    this.box.add(new Mesh(geometry, new MeshLambertMaterial({
      color: new Color(BOX_COLOUR), transparent: true, opacity: 0.7, depthWrite: false,
    })));
    this.box.add(new LineSegments(new EdgesGeometry(geometry),
      new LineBasicMaterial({ color: BOX_EDGE_COLOUR })));
    this.gripPositions = new Float32BufferAttribute(new Float32Array(12), 3);
    const grips = new BufferGeometry();
    grips.setAttribute('position', this.gripPositions);
    this.grips = overlay(new LineSegments(grips, new LineBasicMaterial({ color: GRIP_COLOUR })));
    this.grips.frustumCulled = false; // its bounds change every frame
    this.group.add(this.box, this.grips);
  }

  show(run, i) {
    setPose(this.box, this.partner.poses, 7 * i);
    const g = this.partner.grips;
    for (let h = 0; h < 2; h++) {
      const k = (i * this.nf + this.handFrames[h]) * 7;
      this.gripPositions.setXYZ(2 * h, run.frames[k], run.frames[k + 1], run.frames[k + 2]);
      const j = 6 * i + 3 * h;
      this.gripPositions.setXYZ(2 * h + 1, g[j], g[j + 1], g[j + 2]);
    }
    this.gripPositions.needsUpdate = true;
  }
}

export class Partners {
  constructor(model, run) {
    this.group = new Group();
    this.views = run.partners.filter((p) => p.kind === 'box').map((p) => new BoxView(p, model));
    this.views.forEach((v) => this.group.add(v.group));
  }

  show(run, i) {
    this.views.forEach((v) => v.show(run, i));
  }
}

// The readout line of the interaction forces' magnitudes (null when the run has none).
export function interactionReadout(run, i, frames, format) {
  const names = { lhand: 'left', rhand: 'right', pelvis: 'pelvis' };
  const parts = frames.filter((f) => run.series[`${f}Interaction`]).map((f) => {
    const s = run.series[`${f}Interaction`];
    return `${names[f] || f} ${format(Math.hypot(s[3 * i], s[3 * i + 1], s[3 * i + 2]), 1)} N`;
  });
  return parts.length ? `interaction |F|: ${parts.join(', ')}` : null;
}
