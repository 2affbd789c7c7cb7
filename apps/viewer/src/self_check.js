// The page's self-check, written as JSON into <pre id="braver-check"> for browser tests
// (chromium --dump-dom) and benchmarks. It reports: per run the rows parsed, the columns, the
// URDF's moving joints as loaded, the missing expected columns and the observers; WebGL; every
// console error and uncaught exception since the bundle started; the load time (load_ms, ms from
// navigation start to the frame after the scene's first frame and the plot panels in view drawn;
// first_frame_ms, to the scene's first frame) and its phases; for each time in the URL's
// "#check=t1,t2,..." (s), the row shown, the pose read back from the scene objects and every
// arrow's vector; the "#act=" test steps' states (test_hook.js); "#bench=S": frames/s playing.
const errors = [];

export function captureErrors() {
  const original = console.error.bind(console);
  console.error = (...args) => { errors.push(args.map(String).join(' ')); original(...args); };
  window.addEventListener('error', (e) => errors.push(`uncaught: ${e.message} (${e.filename}:${e.lineno})`));
  window.addEventListener('unhandledrejection', (e) => errors.push(`unhandled rejection: ${e.reason}`));
}

export function recordError(text) { errors.push(text); }

// Options from the URL hash: #check=0.5,1.0&t=1.2&play=1&bench=5
export function hashOptions() {
  const o = {};
  for (const part of location.hash.replace(/^#/, '').split('&')) {
    const [k, v] = part.split('=');
    if (k) o[k] = v === undefined ? '' : decodeURIComponent(v);
  }
  return o;
}

export function writeCheck(result) {
  let el = document.getElementById('braver-check');
  if (!el) {
    el = document.createElement('pre');
    el.id = 'braver-check';
    el.style.display = 'none';
    document.body.appendChild(el);
  }
  result.errors = errors.slice();
  el.textContent = JSON.stringify(result);
}
