// Plays a natural mode in the page's own Meshcat scene, until stopped.
//
// play(answer, period) takes the answer of POST /api/mode: one period of the mode in answer.frames
// frames, per moving object its position [m], quaternion [x, y, z, w], scale and colour [r, g, b,
// opacity] at each frame (parastiff.inspector.mode_frames). Each animation frame of the browser draws
// the phase reached, one period lasting `period` seconds (answer.display_period when not given),
// between the two nearest frames
// (linear; spherical for the quaternions; the last frame wraps to the first). Nothing goes through
// Meshcat's server while a mode plays. stop() puts back the placements and colours the objects had
// when play() began: the pose the page shows, the reference the mode swings about.

function snapshot(node) {
  const object = node.object;
  let colour = null;
  object.traverse((child) => {
    if (colour === null && child.material && child.material.color) {
      colour = [child.material.color.r, child.material.color.g, child.material.color.b, child.material.opacity];
    }
  });
  return {position: object.position.clone(), quaternion: object.quaternion.clone(), scale: object.scale.clone(), colour};
}

function lerp(a, b, u) {
  return a.map((value, i) => value + u * (b[i] - value));
}

export class ModePlayer {
  constructor(viewer) {
    this.viewer = viewer;
    this.data = null;
    this.items = [];
    this.phase = null;    // fraction of the period drawn last (0 ... 1), null when stopped
    this.ticks = 0;       // browser frames drawn since play()
    this.generation = 0;  // bumped by play() and stop(): a mode answer that arrives after a stop is dropped
    this.held = null;     // the phase seek() holds the animation at, null on the wall clock
    this.tick = null;
    this.pending = false;     // draws the next frame of the mode playing
    this.pending = false; // a frame is requested
    this.listeners = [];
  }

  get playing() {
    return this.data ? this.data.mode : null;
  }

  onChange(listener) {
    this.listeners.push(listener);
  }

  play(answer, period = null) {
    this.restore();
    const data = {...answer, display_period: period > 0 ? period : answer.display_period};
    const THREE = MeshCat.THREE;
    this.items = Object.entries(data.tracks).map(([path, track]) => {
      const node = this.viewer.scene_tree.find(path.split("/").filter((part) => part.length > 0));
      return {node, track, saved: snapshot(node)};
    });
    this.data = data;
    this.phase = 0;
    this.ticks = 0;
    const generation = ++this.generation, started = performance.now();
    const a = new THREE.Quaternion(), b = new THREE.Quaternion();
    this.tick = () => {
      if (this.generation !== generation) return;  // a frame asked for by an earlier play()
      this.pending = false;
      this.phase = this.held !== null ? this.held : (((performance.now() - started) / 1000) / data.display_period) % 1;
      const f = this.phase * data.frames, k = Math.floor(f) % data.frames, next = (k + 1) % data.frames, u = f - Math.floor(f);
      for (const {node, track} of this.items) {
        const object = node.object;
        object.position.fromArray(lerp(track.position[k], track.position[next], u));
        a.fromArray(track.quaternion[k]);
        b.fromArray(track.quaternion[next]);
        object.quaternion.slerpQuaternions(a, b, u);
        object.scale.fromArray(lerp(track.scale[k], track.scale[next], u));
        node.set_property("color", lerp(track.color[k], track.color[next], u));
      }
      this.viewer.set_dirty();
      this.ticks += 1;
      if (this.held === null) this.schedule();
    };
    this.pending = false;
    this.schedule();
    this.notify();
  }

  schedule() {
    if (this.pending || !this.tick) return;
    this.pending = true;
    requestAnimationFrame(this.tick);
  }

  // Hold the animation at `phase` (a fraction of the period, 0 ... 1) and draw it at the next browser
  // frame; null goes back to the wall clock. While held, nothing is drawn until the next seek: the
  // browser tests step a mode by frames this way instead of waiting on playback in software WebGL.
  seek(phase) {
    this.held = phase === null ? null : ((Number(phase) % 1) + 1) % 1;
    if (this.data) this.schedule();
  }

  // Stop and put the reference back; false when nothing was playing.
  stop() {
    this.generation += 1;
    this.tick = null;
    this.pending = false;
    if (!this.data) return false;
    this.restore();
    this.data = null;
    this.phase = null;
    this.notify();
    return true;
  }

  restore() {
    for (const {node, saved} of this.items) {
      node.object.position.copy(saved.position);
      node.object.quaternion.copy(saved.quaternion);
      node.object.scale.copy(saved.scale);
      if (saved.colour) node.set_property("color", saved.colour);
    }
    if (this.items.length) this.viewer.set_dirty();
    this.items = [];
  }

  notify() {
    for (const listener of this.listeners) listener(this.data);
  }
}
