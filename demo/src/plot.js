// Line plots on a plain 2D canvas (no WebGL): axes with ticks, any number of series, an optional
// log scale on y, vertical markers (the key times). Sized to the canvas's CSS box.

const AXIS = '#8a96a3';
const GRID = '#2a343f';
const TEXT = '#d8dee6';

/** Tick values in [lo, hi]: steps of 1, 2 or 5 × 10^k, about `count` of them. */
function ticks(lo, hi, count = 6) {
  const span = hi - lo || 1;
  const raw = span / count;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw);
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return out;
}

const fmt = (v) => (Math.abs(v) >= 1000 || (Math.abs(v) < 0.01 && v !== 0) ? v.toExponential(0) : String(Number(v.toPrecision(3))));

/**
 * Draws `series` (`[{ x: number[], y: number[], css, width }]`) on `canvas`.
 * Options: `xLabel`, `title`, `xRange` [lo, hi], `yRange` [lo, hi] (else from the data),
 * `logY` (powers of ten on the axis; values ≤ 0 are dropped), `markers` (x values, dashed lines).
 * Returns the ranges it used.
 */
export function drawPlot(canvas, series, opts = {}) {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(200, canvas.clientWidth);
  const h = Math.max(120, canvas.clientHeight);
  if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
  }
  const g = canvas.getContext('2d');
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.fillStyle = '#0f1419';
  g.fillRect(0, 0, w, h);
  const pad = { l: 62, r: 14, t: 46, b: 36 }; // title, then the legend, above the plot
  const fy = opts.logY ? (v) => (v > 0 ? Math.log10(v) : NaN) : (v) => v;
  let [x0, x1] = opts.xRange ?? [Infinity, -Infinity];
  let [y0, y1] = opts.yRange ? opts.yRange.map(fy) : [Infinity, -Infinity];
  if (!opts.xRange || !opts.yRange) {
    for (const s of series) {
      for (let i = 0; i < s.x.length; i++) {
        const y = fy(s.y[i]);
        if (!Number.isFinite(y)) continue;
        if (!opts.xRange) { x0 = Math.min(x0, s.x[i]); x1 = Math.max(x1, s.x[i]); }
        if (!opts.yRange) { y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
      }
    }
  }
  if (!Number.isFinite(x0)) [x0, x1] = [0, 1];
  if (!Number.isFinite(y0)) [y0, y1] = [0, 1];
  if (opts.logY) { y0 = Math.floor(y0); y1 = Math.max(Math.ceil(y1), y0 + 1); } else if (!opts.yRange) { y0 = Math.min(0, y0); y1 = y1 + 0.05 * (y1 - y0 || 1); }
  if (x1 === x0) x1 = x0 + 1;
  const px = (x) => pad.l + ((x - x0) / (x1 - x0)) * (w - pad.l - pad.r);
  const py = (y) => h - pad.b - ((y - y0) / (y1 - y0)) * (h - pad.t - pad.b);

  g.font = '11px ui-monospace, "DejaVu Sans Mono", monospace';
  g.lineWidth = 1;
  const yt = opts.logY ? Array.from({ length: y1 - y0 + 1 }, (_, i) => y0 + i) : ticks(y0, y1, 5);
  g.textAlign = 'right';
  g.textBaseline = 'middle';
  for (const v of yt) {
    g.strokeStyle = GRID;
    g.beginPath(); g.moveTo(pad.l, py(v)); g.lineTo(w - pad.r, py(v)); g.stroke();
    g.fillStyle = AXIS;
    g.fillText(opts.logY ? `1e${v}` : fmt(v), pad.l - 6, py(v));
  }
  g.textAlign = 'center';
  g.textBaseline = 'top';
  for (const v of ticks(x0, x1, 8)) {
    g.strokeStyle = GRID;
    g.beginPath(); g.moveTo(px(v), pad.t); g.lineTo(px(v), h - pad.b); g.stroke();
    g.fillStyle = AXIS;
    g.fillText(fmt(v), px(v), h - pad.b + 5);
  }
  g.setLineDash([3, 4]);
  g.strokeStyle = '#56616d';
  for (const m of opts.markers ?? []) { g.beginPath(); g.moveTo(px(m), pad.t); g.lineTo(px(m), h - pad.b); g.stroke(); }
  g.setLineDash([]);
  g.strokeStyle = AXIS;
  g.strokeRect(pad.l, pad.t, w - pad.l - pad.r, h - pad.t - pad.b);

  g.save();
  g.beginPath();
  g.rect(pad.l, pad.t, w - pad.l - pad.r, h - pad.t - pad.b);
  g.clip();
  for (const s of series) {
    g.strokeStyle = s.css;
    g.lineWidth = s.width ?? 2;
    g.beginPath();
    let pen = false;
    for (let i = 0; i < s.x.length; i++) {
      const y = fy(s.y[i]);
      if (!Number.isFinite(y)) { pen = false; continue; }
      if (pen) g.lineTo(px(s.x[i]), py(y)); else g.moveTo(px(s.x[i]), py(y));
      pen = true;
    }
    g.stroke();
  }
  g.restore();

  g.fillStyle = TEXT;
  g.textAlign = 'left';
  g.textBaseline = 'top';
  g.font = '600 12.5px system-ui, sans-serif';
  if (opts.title) g.fillText(opts.title, pad.l, 6);
  g.font = '11.5px system-ui, sans-serif';
  g.fillStyle = AXIS;
  g.textAlign = 'right';
  if (opts.xLabel) g.fillText(opts.xLabel, w - pad.r, h - 15);
  g.textAlign = 'left';
  let lx = pad.l;
  const ly = 26;
  for (const s of series) {
    if (!s.label) continue;
    g.fillStyle = s.css;
    g.fillRect(lx, ly + 4, 16, 3);
    g.fillStyle = TEXT;
    g.fillText(s.label, lx + 21, ly);
    lx += 30 + g.measureText(s.label).width;
  }
  return { x: [x0, x1], y: opts.logY ? [10 ** y0, 10 ** y1] : [y0, y1] };
}
