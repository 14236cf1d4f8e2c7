// How errors read: the values in messages, and the wasm side's refusals as RangeErrors with
// rot-core's text.
import * as raw from '#glue';
import templates from '#messages';

/** `v` as a message shows it (arrays: their first 16 numbers). */
export function show(v: unknown): string {
  if (typeof v === 'string') return JSON.stringify(v);
  if (Array.isArray(v) || ArrayBuffer.isView(v)) {
    const a = Array.from(v as ArrayLike<unknown>);
    const items = a.slice(0, 16).map((x) => (Array.isArray(x) ? show(x) : String(x)));
    return `[${items.join(', ')}${a.length > 16 ? ', …' : ''}]`;
  }
  if (v === null) return 'null';
  if (typeof v === 'object') return `an object (${Object.prototype.toString.call(v)})`;
  return `${typeof v} ${String(v)}`;
}

/** What `v` is, for a TypeError's "got …". */
export function typeName(v: unknown): string {
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'an array';
  if (ArrayBuffer.isView(v)) return `a ${v.constructor.name}`;
  return typeof v === 'object' ? `an object (${Object.prototype.toString.call(v)})` : `${typeof v} ${String(v)}`;
}

/**
 * Why the wasm side refused its last call: rot-core's error text (the templates are printed
 * from its `Display` at build time) with the fields of this error filled in.
 */
export function wasmMessage(): string {
  const kind = raw.error_kind();
  const template: string | undefined = (templates as Record<string, string>)[String(kind)];
  if (template === undefined) return `refused by rot-core (error kind ${kind})`;
  return template
    .replace('{e0}', raw.error_number(0).toExponential().replace('e+', 'e'))
    .replace('{0}', String(raw.error_number(0)))
    .replace('{1}', String(raw.error_number(1)))
    .replace('{detail}', raw.error_detail());
}

/** The last refusal of the wasm side, as a RangeError. */
export function refused(where: string, what: string): RangeError {
  return new RangeError(`${where}: ${what}: ${wasmMessage()}`);
}
