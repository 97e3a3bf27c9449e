// The error a stream is refused with: `code` is one of spec/FORMAT.md's error codes (section 8).

export class FormatError extends Error {
  constructor(code, message) {
    super(`${code}: ${message}`);
    this.name = "FormatError";
    this.code = code;
  }
}
