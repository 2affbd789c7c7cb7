// The replay page: reads the embedded runs, builds the scene, the timeline, the plots and the
// summary, and runs the self-check. One animation loop renders the scene when the time or the
// camera changed.
import { BUNDLE_START_MS } from './start_mark.js';
import uplotCss from 'uplot/dist/uPlot.min.css';
import { captureErrors, hashOptions, recordError, writeCheck } from './self_check.js';
import { readRuns } from './run_data.js';
import { Stage } from './stage.js';
import { RunScene } from './run_scene.js';
import { Timeline, disturbanceWindows } from './timeline.js';
import { Plots } from './plots.js';
import { renderSummary } from './summary_table.js';
import { missingColumns, observerNames } from './column_sets.js';
import { runActions } from './test_hook.js';
import * as THREE from 'three';

captureErrors();
const PLOT_CURSOR_MS = 100;  // the plots' cursors move at most 10 times a second while playing
const RUN_SPACING_M = 0.6;  // display offset along world +y (left) between the robots of compared runs

function showProblems(lines, fatal) {
  const el = document.getElementById('braver-errors');
  el.hidden = lines.length === 0;
  el.className = fatal ? 'fatal' : 'warning';
  el.innerHTML = lines.map((l) => `<div>${l.replace(/[&<>]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;' })[c])}</div>`).join('');
}

async function main() {
  const style = document.createElement('style');
  style.textContent = uplotCss;
  document.head.appendChild(style);
  const options = hashOptions();
  // Load phases (ms): the page read and parsed up to the bundle, the libraries' start-up, then
  // each step of main() up to the first rendered frame.
  const phases = { page_ms: BUNDLE_START_MS, libraries_ms: performance.now() - BUNDLE_START_MS };
  let mark = performance.now();
  const phase = (name) => { const now = performance.now(); phases[name] = now - mark; mark = now; };
  let runs;
  try {
    runs = await readRuns(document, phases);
    mark = performance.now();
  } catch (e) {
    showProblems([`cannot read the run data: ${e.message}`], true);
    writeCheck({ ok: false, fatal: e.message });
    return;
  }
  document.getElementById('title').textContent = `braver replay: ${runs.map((r) => r.folder).join(', ')}`;

  const stage = new Stage(document.getElementById('scene'));
  const scenes = runs.map((r, i) => new RunScene(stage.scene, r, i * RUN_SPACING_M, runs.length > 1));
  if (runs.length > 1) stage.camera.position.multiplyScalar(1 + 0.4 * (runs.length - 1));
  phase('scene_ms');
  const problems = [];
  runs.forEach((r, i) => {
    for (const m of missingColumns(r, scenes[i].robot.jointNames))
      problems.push(`${r.folder}/log.csv lacks ${m.missing.join(', ')}: ${m.what} cannot be shown (the rest of the page can)`);
  });
  for (const r of runs) if (r.summaryError) problems.push(r.summaryError);
  showProblems(problems, false);
  if (runs.length > 1)
    document.getElementById('runs').textContent = `robots shifted along world y (left) by ${RUN_SPACING_M} m per run: ` + runs.map((r, i) => `${r.name} +${(i * RUN_SPACING_M).toFixed(1)} m`).join(', ');

  const legend = document.getElementById('legend');
  legend.innerHTML = scenes[0].legend().map((l) => (l.color ? `<div><span style="background:${l.color}"></span>${l.label}</div>` : `<div class="note">${l.label}</div>`)).join('');

  let dirty = true, lastCursorMs = -Infinity;
  const plots = new Plots(document.getElementById('plots'), document.getElementById('picker'), runs, (t) => timeline.seek(t));
  phase('plots_ms');
  const follow = new THREE.Vector3();
  const timeline = new Timeline(document.getElementById('timeline'), Math.min(...runs.map((r) => r.t[0] ?? 0)),
    Math.max(...runs.map((r) => r.duration)), (t) => {
      follow.set(0, 0, 0);
      for (const s of scenes) { s.update(t); follow.add(s.torsoPosition()); }
      follow.divideScalar(scenes.length);
      stage.followTarget(follow);
      // The plots' cursors: at once when paused or seeking, at most every PLOT_CURSOR_MS while
      // playing (each move re-composites the side bar; a software renderer's frames halved with it).
      const now = performance.now();
      if (!timeline.playing || now - lastCursorMs >= PLOT_CURSOR_MS) { plots.setTime(t); lastCursorMs = now; }
      dirty = true;
    });
  window.braverReplay = { stage, scenes, timeline, plots, runs };  // for the console and the benchmark
  const marks = [];
  runs.forEach((r) => {
    for (const w of disturbanceWindows(r)) marks.push({ ...w, kind: 'disturbance', title: `${r.name}: disturbance ${w.start.toFixed(2)}-${w.end.toFixed(2)} s` });
    if (r.summary && r.summary.fell)
      marks.push({ start: r.summary.fall_time_s, end: r.summary.fall_time_s, kind: 'fall', title: `${r.name}: fell at ${r.summary.fall_time_s} s: ${r.summary.reason}` });
  });
  timeline.addMarks(marks);
  const falls = marks.filter((m) => m.kind === 'fall').map((m) => m.title);
  document.getElementById('falls').textContent = falls.join('; ');
  renderSummary(document.getElementById('summary'), runs);
  stage.controls.addEventListener('change', () => { dirty = true; });
  window.addEventListener('resize', () => { dirty = true; });

  // Self-check at the requested times, then the start time (#t=...) and auto-play (#play=1).
  const checks = [];
  for (const t of (options.check || '').split(',').filter((s) => s !== '').map(Number)) {
    timeline.seek(t);
    const s = scenes[0];
    checks.push({ t, row: s.row, t_row: runs[0].t[s.row], ...s.robot.readBack(), external_arrows: scenes.map((x) => x.externalArrows()), arrows: scenes.map((x) => x.arrowVectors()) });
  }
  timeline.seek(options.t !== undefined ? Number(options.t) : timeline.t0);
  if (options.play === '1') timeline.toggle();

  const result = {
    ok: true,
    runs: runs.map((r, i) => ({
      name: r.name, folder: r.folder, rows: r.rows, columns: r.columns.size, joint_names: scenes[i].robot.jointNames,
      observers: observerNames(r), missing: missingColumns(r, scenes[i].robot.jointNames),
      footholds: scenes[i].footholds.marks.length, cart: !!scenes[i].props.cart, box: !!scenes[i].props.box,
    })),
    webgl: stage.webglOk(), plots: plots.describe(), problems, marks: marks.map((m) => m.title), checks, phases,
  };
  phase('rest_ms');
  let frames = 0, benchStart = null, renderMs = 0;
  const benchSeconds = options.bench ? Number(options.bench) : 0;
  // Adaptive resolution: while playing, half resolution once frames average over 40 ms (the
  // interval's running mean); full resolution again when paused.
  let lastNow = null, meanInterval = 16;
  function frame(now) {
    timeline.frame(now);
    if (timeline.playing && lastNow !== null) {
      meanInterval = 0.8 * meanInterval + 0.2 * (now - lastNow);
      if (meanInterval > 40 && stage.scale === 1) { stage.setScale(0.5); dirty = true; }
    } else if (!timeline.playing && stage.scale !== 1) {
      stage.setScale(1);
      meanInterval = 16;
      dirty = true;
    }
    lastNow = now;
    if (dirty) {
      const r0 = performance.now();
      stage.render();
      renderMs += performance.now() - r0;
      dirty = false;
      ++frames;
    }
    if (result.load_ms === undefined) {
      // first_frame_ms: the first frame's callback, the scene rendered (what load_ms was before the
      // plots were drawn lazily); load_ms: the next frame once the panels in view are drawn too.
      if (result.first_frame_ms === undefined) result.first_frame_ms = performance.now();
      if (!plots.settled) { requestAnimationFrame(frame); return; }  // the panels in view are drawn first
      result.load_ms = performance.now();
      result.plots = plots.describe();
      phases.first_render_ms = renderMs;
      phases.plots_in_view_ms = plots.drawMs;
      writeCheck(result);
      if (benchSeconds > 0) timeline.toggle();  // 1 s of warm-up (shaders compile as arrows appear), then counted
      if (options.act) {
        runActions(options.act, timeline, plots)
          .then((states) => { result.actions = states; result.plots = plots.describe(); writeCheck(result); });
      }
    } else if (benchSeconds > 0 && benchStart === null && result.bench === undefined && now - result.load_ms >= 1000) {
      benchStart = now; frames = 0; renderMs = 0;
    } else if (benchStart !== null && now - benchStart >= benchSeconds * 1000) {
      result.bench = { seconds: (now - benchStart) / 1000, frames, fps: frames / ((now - benchStart) / 1000), render_ms_per_frame: renderMs / Math.max(1, frames), resolution_scale: stage.scale };
      benchStart = null;
      writeCheck(result);
    }
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
}

main().catch((e) => {
  recordError(`replay page: ${e.stack || e}`);
  showProblems([`the replay page failed: ${e.message}`], true);
  writeCheck({ ok: false, fatal: String(e.message) });
});
