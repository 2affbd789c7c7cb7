// The plots beside the scene (uPlot): one panel per quantity, every row of the log (never
// decimated), x = t (s). A vertical cursor line follows the replay time; a click in a panel
// seeks the replay to the clicked time; the column picker adds a panel for any other column.
// With several runs, each series is "<run>: <column>".
import uPlot from 'uplot';
import { observerNames } from './column_sets.js';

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
    const x = runs.length === 1 ? runs[0].t : null;
    this.shared = x;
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

  addPanel(title, unit, cols, first = false) {
    const d = this.data(cols);
    if (!d) return null;
    const div = document.createElement('div');
    div.className = 'panel';
    if (first) this.root.prepend(div); else this.root.appendChild(div);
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
    const panel = { title, cols, plot, line, div };
    this.panels.push(panel);
    if (this.t !== undefined) this.setTime(this.t);
    return panel;
  }

  setTime(t) {
    this.t = t;
    for (const p of this.panels) p.line.style.left = `${p.plot.valToPos(t, 'x')}px`;
  }

  // [{title, series, points}] for the self-check.
  describe() {
    return this.panels.map((p) => ({ title: p.title, series: p.plot.series.length - 1, points: p.plot.data[0].length }));
  }
}
