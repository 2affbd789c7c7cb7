// Log parsing: reads the runs the C++ ReplayPage writer embedded in the page
// (<script type="application/json" id="braver-data">) and decodes their columns.
//
// Data block: {"runs": [{"name", "folder", "urdf" (URDF text), "summary" (summary.json's text or null),
//   "rows", "columns": [{"name", "unit", "enc", "data" | "value"}]}]}
// enc "f64" / "f32": little-endian IEEE doubles / floats in base64; "const": every row equals
// "value" (flags that never change). Column names and units are the log.csv header's
// ("name [unit]"); time is the column "t" (s).

function decodeBase64(text) {
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(text).buffer;  // native (Chromium 140+)
  const bin = atob(text);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return bytes.buffer;
}

function decodeColumn(c, rows) {
  if (c.enc === 'const') return new Float64Array(rows).fill(c.value);
  const buffer = decodeBase64(c.data);
  const values = c.enc === 'f64' ? new Float64Array(buffer) : c.enc === 'f32' ? new Float32Array(buffer) : null;
  if (!values) throw new Error(`column '${c.name}': unknown encoding '${c.enc}' (expected f64, f32 or const)`);
  if (values.length !== rows) throw new Error(`column '${c.name}': ${values.length} values for ${rows} rows`);
  return values;
}

// One run: columns by name, the time column, and the row shown at a time.
export class Run {
  constructor(raw) {
    this.name = raw.name;
    this.folder = raw.folder;
    this.urdf = raw.urdf;
    // summary.json arrives as text: a file that is not JSON is reported, not fatal.
    this.summary = null;
    this.summaryError = null;
    if (raw.summary !== null && raw.summary !== undefined) {
      try { this.summary = JSON.parse(raw.summary); } catch (e) { this.summaryError = `${this.folder}/summary.json is not valid JSON: ${e.message}`; }
    }
    this.rows = raw.rows;
    this.columns = new Map();
    this.units = new Map();
    this.encodings = new Map();
    for (const c of raw.columns) {
      this.columns.set(c.name, decodeColumn(c, raw.rows));
      this.units.set(c.name, c.unit);
      this.encodings.set(c.name, c.enc);
    }
    this.t = this.columns.get('t');
    if (!this.t) throw new Error(`run '${this.name}': the log has no time column 't [s]'`);
  }

  has(name) { return this.columns.has(name); }
  col(name) { return this.columns.get(name); }
  value(name, row) { const c = this.columns.get(name); return c ? c[row] : undefined; }
  get duration() { return this.rows ? this.t[this.rows - 1] : 0; }

  // The last row whose time is <= t (sample and hold, as the log was recorded); 0 before the first.
  rowAt(t) {
    let lo = 0, hi = this.rows - 1;
    if (hi < 0 || t <= this.t[0]) return 0;
    if (t >= this.t[hi]) return hi;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (this.t[mid] <= t) lo = mid; else hi = mid;
    }
    return lo;
  }
}

export function readRuns(doc) {
  const el = doc.getElementById('braver-data');
  if (!el) throw new Error('the page has no data block (#braver-data): make it with braver view');
  const raw = JSON.parse(el.textContent);
  if (!raw.runs || raw.runs.length === 0) throw new Error('the data block holds no run');
  return raw.runs.map((r) => new Run(r));
}
