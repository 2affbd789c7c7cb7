// The plots beside the scene (uPlot): one panel per quantity, every row of the log (never
// decimated), x = t (s). A vertical cursor line follows the replay time; a click in a panel
// seeks the replay to the clicked time; the column picker adds a panel for any other column.
// With several runs, each series is "<run>: <column>". A panel's uPlot is created when the panel
// first comes within 300 px of the side bar's view (IntersectionObserver), so the page loads
// without drawing the panels below the fold (each is 15,000 points per series for a 30 s run).
import uPlot from 'uplot';
import { observerNames } from './column_sets.js';

const PANEL_HEIGHT_PX = 190;  // a drawn panel: title, 150 px plot, legend
const PALETTE = ['#d62728', '#1f77b4', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#e377c2', '#8c564b', '#bcbd22', '#7f7f7f'];

// The standard panels for a run: [{title, unit, cols}]; a column the log lacks is left out.
export function standardPanels(run) {
  const obs = observerNames(run);
  const ext = (kind, axis) => [`${kind}_true_${axis}`, ...obs.map((o) => `${kind}_${o}_${axis}`)];
  return [
    { title: 'velocity', unit: 'm/s', cols: ['base_vx', 'base_vy', 'base_vz'] },
    { title: 'roll / pitch', unit: 'rad', cols: ['roll', 'pitch'] },
    { title: 'height', unit: 'm', cols: ['base_z', 'com_des_z'] },
    { title: 'external force x', unit: 'N', cols: ext('f_ext', 'x') },
    { title: 'external force y', unit: 'N', cols: ext('f_ext', 'y') },
    { title: 'external force z', unit: 'N', cols: ext('f_ext', 'z') },
    { title: 'external torque x (roll)', unit: 'N m', cols: ext('tau_ext', 'x') },
    { title: 'external torque y (pitch)', unit: 'N m', cols: ext('tau_ext', 'y') },
    { title: 'contact forces z', unit: 'N', cols: ['grf_left_z', 'grf_right_z', 'grf_est_left_z', 'grf_est_right_z'] },
  ];
}

export class Plots {
  constructor(root, picker, runs, onSeek) {
    this.root = root;
    this.runs = runs;
    this.onSeek = onSeek;
    this.panels = [];
    this.drawMs = 0;  // time spent creating panels' uPlots (ms)
    // settled: the observer's first report came (the panels then in view are drawn).
    this.settled = typeof IntersectionObserver !== 'function';
    this.observer = this.settled ? null : new IntersectionObserver((entries) => {
      for (const e of entries) if (e.isIntersecting) this.draw(this.panels.find((p) => p.div === e.target));
      this.settled = true;
    }, { root: root.parentElement, rootMargin: '300px 0px' });
    for (const p of standardPanels(runs[0])) this.addPanel(p.title, p.unit, p.cols);
    const all = [...new Set(runs.flatMap((r) => [...r.columns.keys()]))].filter((c) => c !== 't').sort();
    picker.innerHTML = `<select id="column-picker"><option value="">add a plot of column...</option>${all.map((c) => `<option>${c}</option>`).join('')}</select>`;
    const sel = picker.querySelector('select');
    sel.addEventListener('change', () => {
      if (!sel.value) return;
      const unit = runs.find((r) => r.has(sel.value)).units.get(sel.value);
      this.addPanel(sel.value, unit, [sel.value], true);
      sel.value = '';
    });
  }

  // Data aligned on one time axis: [t, y...] with one series per (run, column) present.
  data(cols) {
    const series = [];
    const tables = [];
    for (const run of this.runs)
      for (const c of cols)
        if (run.has(c)) {
          series.push({ label: this.runs.length > 1 ? `${run.name}: ${c}` : c });
          tables.push([run.t, run.col(c)]);
        }
    if (series.length === 0) return null;
    if (this.runs.length === 1) return { series, data: [this.runs[0].t, ...tables.map((tb) => tb[1])] };
    return { series, data: uPlot.join(tables) };
  }

  // A panel of `cols` (those the runs have); `first`: at the top, drawn at once (the picker's).
  addPanel(title, unit, cols, first = false) {
    const d = this.data(cols);
    if (!d) return null;
    const div = document.createElement('div');
    div.className = 'panel';
    div.style.minHeight = `${PANEL_HEIGHT_PX}px`;
    if (first) this.root.prepend(div); else this.root.appendChild(div);
    const panel = { title, unit, cols, d, plot: null, line: null, div };
    if (first) this.panels.unshift(panel); else this.panels.push(panel);
    if (first || !this.observer) this.draw(panel);
    else this.observer.observe(div);
    return panel;
  }

  // Creates the panel's uPlot (once).
  draw(panel) {
    if (!panel || panel.plot) return;
    const start = performance.now();
    if (this.observer) this.observer.unobserve(panel.div);
    const { title, unit, d, div } = panel;
    const width = Math.max(320, this.root.clientWidth - 8);
    const opts = {
      title: `${title} [${unit}]`, width, height: 150,
      scales: { x: { time: false } },
      legend: { live: false },
      cursor: { drag: { x: false, y: false } },
      series: [{ label: 't [s]' }, ...d.series.map((s, i) => ({ label: s.label, stroke: PALETTE[i % PALETTE.length], width: 1 }))],
      axes: [{ label: 't [s]', size: 30 }, { size: 50 }],
    };
    const plot = new uPlot(opts, d.data, div);
    const line = document.createElement('div');
    line.className = 'replay-cursor';
    plot.over.appendChild(line);
    plot.over.addEventListener('click', (e) => this.onSeek(plot.posToVal(e.offsetX, 'x')));
    panel.plot = plot;
    panel.line = line;
    panel.d = null;
    if (this.t !== undefined) this.placeCursor(panel);
    this.drawMs += performance.now() - start;
  }

  placeCursor(p) {
    const x = p.plot.valToPos(this.t, 'x');
    if (x !== p.x) { p.x = x; p.line.style.transform = `translateX(${x}px)`; }
  }

  setTime(t) {
    this.t = t;
    for (const p of this.panels) if (p.plot) this.placeCursor(p);
  }

  // [{title, series, points, drawn}] for the self-check (drawn: its uPlot exists).
  describe() {
    return this.panels.map((p) => ({
      title: p.title, series: p.plot ? p.plot.series.length - 1 : p.d.series.length,
      points: p.plot ? p.plot.data[0].length : p.d.data[0].length, drawn: !!p.plot,
    }));
  }
}
