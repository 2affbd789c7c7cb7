// Log parsing: reads the runs the C++ ReplayPage writer embedded in the page
// (<script type="application/json" id="braver-data">) and decodes their columns.
//
// Data block: {"runs": [{"name", "folder", "urdf" (URDF text), "summary" (summary.json's text or null),
//   "rows", "columns": [{"name", "unit", "enc", "value"?}], "packed"}]}
// enc "const": every row equals "value" (flags that never change); "f32" / "f64": IEEE floats /
// doubles, in "packed" (apps/column_packer.h): base64 of the deflated (zlib) payload that holds,
// column after column, w planes of n bytes (w = 4 or 8 bytes per value, n rows), plane k byte k of
// d_i = b_i - b_{i-1} mod 2^(8w), b_i the value's bits as an unsigned integer (b_-1 = 0).
// Column names and units are the log.csv header's ("name [unit]"); time is the column "t" (s).

function decodeBase64(text) {
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(text);  // native (Chromium 140+)
  const bin = atob(text);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return bytes;
}

// zlib inflate by the browser's DecompressionStream (native zlib). The input is handed over as
// one chunk of a ReadableStream: through a Blob's stream() it took twice as long (the blob is read
// back from the browser process).
async function inflate(bytes, name) {
  const input = new ReadableStream({ start(c) { c.enqueue(bytes); c.close(); } });
  try {
    return new Uint8Array(await new Response(input.pipeThrough(new DecompressionStream('deflate'))).arrayBuffer());
  } catch (e) {
    throw new Error(`run '${name}': its packed log does not inflate (${e.message}): remake the page with braver view`);
  }
}

// One float column from the payload at `at`: gathers its byte planes into 32-bit words and
// prefix-sums them mod 2^32 (float32) or, as low and high words with the carry, mod 2^64.
function unpackColumn(p, at, n, width) {
  const words = new Uint32Array((n * width) / 4);
  if (width === 4) {
    let b = 0;
    for (let i = 0; i < n; ++i) {
      b = (b + (p[at + i] | (p[at + n + i] << 8) | (p[at + 2 * n + i] << 16) | (p[at + 3 * n + i] << 24))) >>> 0;
      words[i] = b;
    }
    return new Float32Array(words.buffer);
  }
  let lo = 0, hi = 0;
  const plane = (k, i) => p[at + k * n + i];
  for (let i = 0; i < n; ++i) {
    const dlo = (plane(0, i) | (plane(1, i) << 8) | (plane(2, i) << 16) | (plane(3, i) << 24)) >>> 0;
    const dhi = (plane(4, i) | (plane(5, i) << 8) | (plane(6, i) << 16) | (plane(7, i) << 24)) >>> 0;
    const sum = lo + dlo;
    lo = sum >>> 0;
    hi = (hi + dhi + (sum >= 4294967296 ? 1 : 0)) >>> 0;
    words[2 * i] = lo; words[2 * i + 1] = hi;
  }
  return new Float64Array(words.buffer);
}

const WIDTH = { f32: 4, f64: 8 };

// One run: columns by name, the time column, and the row shown at a time.
export class Run {
  // raw: the run's object in the data block; payload: its "packed" bytes, inflated.
  constructor(raw, payload) {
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
    let at = 0;
    for (const c of raw.columns) {
      let values;
      if (c.enc === 'const') values = new Float64Array(raw.rows).fill(c.value);
      else if (WIDTH[c.enc]) {
        const bytes = raw.rows * WIDTH[c.enc];
        if (at + bytes > payload.length) throw new Error(`column '${c.name}': the packed data ends after ${payload.length} bytes (${raw.rows} rows expected): remake the page with braver view`);
        values = unpackColumn(payload, at, raw.rows, WIDTH[c.enc]);
        at += bytes;
      } else throw new Error(`column '${c.name}': unknown encoding '${c.enc}' (expected f64, f32 or const)`);
      this.columns.set(c.name, values);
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

// phases: gets json_ms, base64_ms, inflate_ms, unpack_ms (the load's steps, for the self-check).
export async function readRuns(doc, phases = {}) {
  let mark = performance.now();
  const step = (name) => { const now = performance.now(); phases[name] = now - mark; mark = now; };
  const el = doc.getElementById('braver-data');
  if (!el) throw new Error('the page has no data block (#braver-data): make it with braver view');
  const raw = JSON.parse(el.textContent);
  if (!raw.runs || raw.runs.length === 0) throw new Error('the data block holds no run');
  step('json_ms');
  const packed = raw.runs.map((r) => decodeBase64(r.packed || ''));
  step('base64_ms');
  const payloads = await Promise.all(raw.runs.map((r, i) => inflate(packed[i], r.name)));
  step('inflate_ms');
  const runs = raw.runs.map((r, i) => new Run(r, payloads[i]));
  step('unpack_ms');
  return runs;
}
