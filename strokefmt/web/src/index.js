// strokefmt's stroke streams in JavaScript: a reader of both encodings, written from spec/FORMAT.md (browsers
// and Node alike; no dependencies).
//
//   decode(bytes) -> {header, count, columns, records}
//
// `records` holds every member's records in stream order, each the values of its columns in schema order,
// packed little-endian with no padding (the binary record layout, whatever the encoding); `columns` is
// [[name, type], ...].  A stream the spec refuses throws a FormatError whose `code` is the spec's error code.

import { readBinary, concat } from "./binary.js";
import { FormatError } from "./errors.js";
import { MAGIC, TEXT_MAGIC, WHITE, sameLayout } from "./members.js";
import { StrokeStream } from "./stream.js";
import { readText } from "./text.js";

export { FormatError, StrokeStream };

/** The painting of a whole stream (a Uint8Array): every member's records after the first's. */
export function decode(bytes) {
  const data = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  if (!data.length) throw new FormatError("empty", "the input is empty");
  let pos = 0;
  let header = null;
  const parts = [];
  let count = 0;
  for (;;) {
    const [member, records, n, after] = readMember(data, pos);
    if (header === null) {
      header = member;
    } else if (!sameLayout(member, header)) {
      throw new FormatError("member", "a later member differs in canvas, colour space, brushes or columns");
    }
    parts.push(records);
    count += n;
    pos = after;
    while (pos < data.length && WHITE.has(data[pos])) pos++;
    if (pos === data.length) break;
  }
  const { layout, ...rest } = header;
  return { header: rest, count, columns: header.columns.map((c) => [...c]),
    records: concat(parts, count * layout.size) };
}

function readMember(data, pos) {
  const rest = [...data.subarray(pos, pos + 8)];
  const is = (magic) => rest.length === 8 && magic.every((b, i) => rest[i] === b);
  if (is(MAGIC)) return readBinary(data, pos + 8);
  if (is(TEXT_MAGIC)) return readText(data, pos);
  const starts = (magic) => rest.every((b, i) => magic[i] === b);
  if (starts(MAGIC) || starts(TEXT_MAGIC)) throw new FormatError("truncated", "the stream ends inside its magic");
  throw new FormatError("bad-magic", "neither a binary nor a text stroke stream");
}

