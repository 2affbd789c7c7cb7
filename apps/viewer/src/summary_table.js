// The run's summary.json as a small table (one column per run when the page compares runs).
const fmt = (v) => (typeof v === 'number' ? (Number.isInteger(v) ? String(v) : v.toPrecision(4)) : v === null || v === undefined ? '' : String(v));
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);

export function renderSummary(root, runs) {
  const keys = [...new Set(runs.flatMap((r) => (r.summary ? Object.keys(r.summary) : [])))];
  if (keys.length === 0) { root.innerHTML = '<p>no summary.json in the run folder</p>'; return; }
  const head = runs.length > 1 ? `<tr><th></th>${runs.map((r) => `<th>${esc(r.name)}</th>`).join('')}</tr>` : '';
  const rows = keys.map((k) => `<tr><th>${esc(k)}</th>${runs.map((r) => `<td>${esc(fmt(r.summary ? r.summary[k] : ''))}</td>`).join('')}</tr>`);
  root.innerHTML = `<table>${head}${rows.join('')}</table>`;
}
