// A stroke stream read as it arrives (chunks of a fetch body): each whole DATA chunk, or each run of whole text
// lines, is checked and handed on at once, so a painting starts to draw before it is all here.  The outcome is
// decode()'s: the same records, and the same error codes (a fault is found as soon as its bytes are here).

import { readBinaryHeader, readChunk } from "./binary.js";
import { FormatError } from "./errors.js";
import { LIMITS, checkValues } from "./header.js";
import { MAGIC, TEXT_MAGIC, WHITE, sameLayout } from "./members.js";
import { dataFields, endLine, packRows, readTextHeader } from "./text.js";

export class StrokeStream {
  constructor() {
    this.store = null;  // the bytes read and not yet passed over live in data, a view of store
    this.data = new Uint8Array(0);
    this.pos = 0;
    this.header = null;  // the first member's, once it is here
    this.count = 0;  // records handed on so far
    this.member = null;  // {binary, h, vertex, total}
    this.ended = false;
    this.seen = false;
    this.scanned = 0;  // how far a text header has been scanned, from its member's start
  }

  /** Take the next bytes; returns the records (Uint8Arrays, packed as decode()'s) that are now whole. */
  push(chunk) {
    if (chunk.length) this.seen = true;
    const pending = this.data.length - this.pos;
    if (!this.store || pending + chunk.length > this.store.length - (this.data.byteOffset + this.data.length)) {
      // a store twice what is needed, the unread bytes moved to its start: each byte is copied a few times at
      // most, however small the pieces
      const store = new Uint8Array(Math.max(2 * (pending + chunk.length), 65536));
      store.set(this.data.subarray(this.pos));
      [this.store, this.data, this.pos] = [store, store.subarray(0, pending), 0];
    }
    const start = this.data.byteOffset;
    this.store.set(chunk, start + this.data.length);
    this.data = this.store.subarray(start, start + this.data.length + chunk.length);
    return this.#drain();
  }

  /** The stream is over: returns its last records, or throws as decode() would for what is left. */
  end() {
    this.ended = true;
    if (!this.seen) throw new FormatError("empty", "the input is empty");
    const out = this.#drain();
    if (this.member || this.header === null) throw new FormatError("truncated", "the stream ends inside a member");
    return out;
  }

  #drain() {
    const out = [];
    for (;;) {
      const size = this.member?.h.layout.size;
      let step;
      try {
        step = this.member ? this.#inMember() : this.#nextMember();
      } catch (err) {
        if (err instanceof FormatError && err.code === "truncated" && !this.ended) break;  // more is on its way
        throw err;
      }
      if (step === null) break;
      if (step.length) {
        out.push(step);
        this.count += step.length / size;
      }
    }
    return out;
  }

  #nextMember() {
    while (this.pos < this.data.length && this.header !== null && WHITE.has(this.data[this.pos])) this.pos++;
    const rest = [...this.data.subarray(this.pos, this.pos + 8)];
    if (!rest.length) return null;
    const starts = (magic) => rest.every((b, i) => magic[i] === b);
    if (!starts(MAGIC) && !starts(TEXT_MAGIC)) {
      throw new FormatError("bad-magic", "neither a binary nor a text stroke stream");
    }
    if (rest.length < 8) throw new FormatError("truncated", "the stream ends inside its magic");
    const binary = starts(MAGIC);
    if (!binary && !this.ended && !this.#textHeaderHere()) return null;
    const [h, next] = binary ? readBinaryHeader(this.data, this.pos + 8) : readTextHeader(this.data, this.pos);
    this.scanned = 0;
    if (this.header === null) this.header = h;
    else if (!sameLayout(h, this.header)) {
      throw new FormatError("member", "a later member differs in canvas, colour space, brushes or columns");
    }
    this.member = { binary, h, vertex: null, total: 0 };
    this.pos = next;
    return new Uint8Array(0);
  }

  /** Whether a text header is all here: its lines are scanned once each, as they come (a header of many lines,
   * or of one long one, is not read again at every piece), up to the first line that is not a header line. */
  #textHeaderHere() {
    const { data } = this;
    let at = this.pos + (this.scanned || 0);
    if (!this.scanned) {  // (the '#strokes' line first)
      const lf = data.indexOf(0x0a, at);
      if (lf < 0) return this.#tooLong(at);
      at = lf + 1;
    }
    for (;;) {
      this.scanned = at - this.pos;
      if (at >= data.length) return false;
      if (data[at] !== 0x23) return true;
      const lf = data.indexOf(0x0a, at);
      if (lf < 0) return this.#tooLong(at);
      if (/^#end(?:[ \t]+[0-9]+)?[ \t\r]*$/.test(String.fromCharCode(...data.subarray(at, Math.min(lf, at + 64))))) {
        return true;
      }
      at = lf + 1;
      if (at - this.pos > LIMITS.header) return true;  // (the header's reader says what is over)
    }
  }

  /** A line that has no end yet: whether it is over the line limit already (then its reader says so). */
  #tooLong(at) {
    return this.data.length - at > LIMITS.line + 1;
  }

  #inMember() {
    const m = this.member;
    if (m.binary) {
      const chunk = readChunk(m.h, this.data, this.pos, m.vertex, m.total);
      this.pos = chunk.next;
      if (chunk.done) {
        this.member = null;
        return new Uint8Array(0);
      }
      [m.vertex, m.total] = [chunk.vertex, m.total + chunk.n];
      return chunk.records.slice();
    }
    return this.#textLines(m);
  }

  #textLines(m) {
    const rows = [];
    let at = this.pos;
    for (;;) {
      const lf = this.data.indexOf(0x0a, at);
      if (lf < 0) {
        if (this.data.length - at > LIMITS.line + 1) throw new FormatError("limit", "a line over 1 MiB");
        if (rows.length || !this.ended) break;
        throw new FormatError("truncated", "no #end");
      }
      if (lf - at > LIMITS.line) throw new FormatError("limit", "a line over 1 MiB");
      const line = this.data.subarray(at, lf > at && this.data[lf - 1] === 0x0d ? lf - 1 : lf);
      if (line[0] === 0x23) {
        const declared = endLine(line);
        const records = this.#textRecords(m, rows);
        const total = m.total;
        if (declared !== undefined && BigInt(declared) !== BigInt(total)) {
          throw new FormatError("count", `#end ${declared}, the data hold ${total} strokes`);
        }
        [this.pos, this.member] = [lf + 1, null];
        return records;
      }
      const fields = dataFields(m.h, line);
      if (fields) rows.push(fields);
      at = lf + 1;
    }
    this.pos = at;
    return rows.length ? this.#textRecords(m, rows) : null;
  }

  #textRecords(m, rows) {
    const records = packRows(m.h, rows);
    m.vertex = checkValues(m.h, new DataView(records.buffer), 0, rows.length, m.vertex);
    m.total += rows.length;
    return records;
  }
}
