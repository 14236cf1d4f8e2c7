// Number formatting of the read-outs. Shared with the test (Node imports this file), so the test
// can check the displayed text against values it computes with the package itself.

/** Fixed-point text with a sign column; -0 and tiny negatives that round to zero print as 0. */
export function num(x, digits = 6) {
  if (!Number.isFinite(x)) return String(x);
  let s = x.toFixed(digits);
  if (/^-0\.?0*$/.test(s)) s = s.slice(1);
  return x >= 0 || s[0] !== '-' ? ` ${s}` : s;
}

/** A vector as `[ a, b, c ]` with fixed digits. */
export function vec(v, digits = 6) {
  return `[${Array.from(v, (x) => num(x, digits)).join(',')} ]`;
}

/** Degrees with one decimal and a degree sign. */
export function deg(x, digits = 2) {
  return `${num(x, digits).trim()}°`;
}
