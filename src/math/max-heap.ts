/** A binary max-heap of numeric keys, each carrying three integers: the branch-and-bound queue of finite.ts. */

/** The heap: keys and their three integers in parallel arrays, grown by doubling. */
export class MaxHeap {
  private key = new Float64Array(64);
  private a = new Int32Array(64);
  private b = new Int32Array(64);
  private c = new Int32Array(64);
  /** How many entries it holds. */
  size = 0;

  /** Adds `key` carrying (a, b, c). */
  push(key: number, a: number, b: number, c: number): void {
    if (this.size === this.key.length) this.grow();
    let at = this.size++;
    while (at > 0) {
      const up = (at - 1) >> 1;
      if ((this.key[up] as number) >= key) break;
      this.move(up, at);
      at = up;
    }
    this.set(at, key, a, b, c);
  }

  /** The largest key (the heap must not be empty). */
  topKey(): number {
    return this.key[0] as number;
  }

  /** Removes the entry of the largest key and writes its three integers to `out`. */
  pop(out: Int32Array): void {
    out[0] = this.a[0] as number;
    out[1] = this.b[0] as number;
    out[2] = this.c[0] as number;
    const last = --this.size;
    const key = this.key[last] as number,
      a = this.a[last] as number,
      b = this.b[last] as number,
      c = this.c[last] as number;
    let at = 0;
    for (;;) {
      let child = 2 * at + 1;
      if (child >= last) break;
      if (child + 1 < last && (this.key[child + 1] as number) > (this.key[child] as number)) child++;
      if ((this.key[child] as number) <= key) break;
      this.move(child, at);
      at = child;
    }
    if (last > 0) this.set(at, key, a, b, c);
  }

  /** Copies entry `from` to slot `to`. */
  private move(from: number, to: number): void {
    this.set(
      to,
      this.key[from] as number,
      this.a[from] as number,
      this.b[from] as number,
      this.c[from] as number,
    );
  }

  /** Writes an entry to slot `at`. */
  private set(at: number, key: number, a: number, b: number, c: number): void {
    this.key[at] = key;
    this.a[at] = a;
    this.b[at] = b;
    this.c[at] = c;
  }

  /** Doubles the arrays. */
  private grow(): void {
    const n = 2 * this.key.length;
    const key = new Float64Array(n),
      a = new Int32Array(n),
      b = new Int32Array(n),
      c = new Int32Array(n);
    key.set(this.key);
    a.set(this.a);
    b.set(this.b);
    c.set(this.c);
    [this.key, this.a, this.b, this.c] = [key, a, b, c];
  }
}
