// The timeline: replay time t (s, the log's time), play/pause, speed 0.1x to 4x, a scrub
// slider with marks for the disturbance windows (rows where any dist_* column is non-zero) and
// the fall (summary.json fall_time_s, with its reason). Keys: space play/pause, left/right
// step 0.1 s (shift: 1 s), up/down speed, Home/End.
export const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 4];

// Disturbance windows [{start, end}] (s) of a run: maximal runs of rows with a non-zero dist_*.
export function disturbanceWindows(run) {
  const cols = [...run.columns.keys()].filter((c) => c.startsWith('dist_')).map((c) => run.col(c));
  const out = [];
  let start = null;
  for (let i = 0; i < run.rows; ++i) {
    const on = cols.some((c) => c[i] !== 0);
    if (on && start === null) start = run.t[i];
    if (!on && start !== null) { out.push({ start, end: run.t[i] }); start = null; }
  }
  if (start !== null) out.push({ start, end: run.t[run.rows - 1] });
  return out;
}

export class Timeline {
  constructor(root, t0, t1, onTime) {
    this.t0 = t0; this.t1 = t1; this.t = t0;
    this.onTime = onTime;
    this.playing = false;
    this.speed = 1;
    this.last = null;
    root.innerHTML = `
      <button id="play" title="space">&#9654; play</button>
      <select id="speed" title="up/down arrows">${SPEEDS.map((s) => `<option value="${s}"${s === 1 ? ' selected' : ''}>${s}x</option>`).join('')}</select>
      <div id="track"><div id="marks"></div><input id="scrub" type="range" min="${t0}" max="${t1}" step="0.002" value="${t0}"></div>
      <span id="time"></span>`;
    this.play = root.querySelector('#play');
    this.speedSel = root.querySelector('#speed');
    this.scrub = root.querySelector('#scrub');
    this.marks = root.querySelector('#marks');
    this.timeText = root.querySelector('#time');
    this.play.addEventListener('click', () => this.toggle());
    this.speedSel.addEventListener('change', () => { this.speed = Number(this.speedSel.value); });
    this.scrub.addEventListener('input', () => this.seek(Number(this.scrub.value)));
    window.addEventListener('keydown', (e) => this.key(e));
  }

  key(e) {
    if (e.target && (e.target.tagName === 'SELECT' || e.target.tagName === 'INPUT') && e.key !== ' ') return;
    const step = e.shiftKey ? 1 : 0.1;
    if (e.key === ' ') this.toggle();
    else if (e.key === 'ArrowRight') this.seek(this.t + step);
    else if (e.key === 'ArrowLeft') this.seek(this.t - step);
    else if (e.key === 'ArrowUp') this.setSpeed(+1);
    else if (e.key === 'ArrowDown') this.setSpeed(-1);
    else if (e.key === 'Home') this.seek(this.t0);
    else if (e.key === 'End') this.seek(this.t1);
    else return;
    e.preventDefault();
  }

  setSpeed(dir) {
    const i = Math.max(0, Math.min(SPEEDS.length - 1, SPEEDS.indexOf(this.speed) + dir));
    this.speed = SPEEDS[i];
    this.speedSel.value = String(this.speed);
  }

  // Marks on the track: [{start, end, kind, title}] (end == start for an instant).
  addMarks(marks) {
    const span = this.t1 - this.t0 || 1;
    for (const m of marks) {
      const d = document.createElement('div');
      d.className = 'mark ' + m.kind;
      d.title = m.title;
      d.style.left = `${(100 * (m.start - this.t0)) / span}%`;
      d.style.width = m.end > m.start ? `${(100 * (m.end - m.start)) / span}%` : '3px';
      this.marks.appendChild(d);
    }
  }

  toggle() {
    this.playing = !this.playing;
    if (this.playing && this.t >= this.t1) this.t = this.t0;
    this.play.innerHTML = this.playing ? '&#10074;&#10074; pause' : '&#9654; play';
    this.last = null;
    if (!this.playing) this.seek(this.t);  // what lags while playing (the plots' cursors) catches up
  }

  seek(t) {
    this.t = Math.max(this.t0, Math.min(this.t1, t));
    this.scrub.value = String(this.t);
    this.timeText.textContent = `t = ${this.t.toFixed(3)} s / ${this.t1.toFixed(2)} s`;
    this.onTime(this.t);
  }

  // Called once per animation frame with the frame's timestamp (ms): advances t while playing.
  frame(nowMs) {
    if (this.playing) {
      if (this.last !== null) this.seek(this.t + ((nowMs - this.last) / 1000) * this.speed);
      this.last = nowMs;
      if (this.t >= this.t1) this.toggle();
    }
  }
}
