// Drag messages: at most one in flight; while it is, only the latest position waits.
// So a fast mouse never builds a queue and the last position is always sent.

export class Coalescer<T> {
  private pending: T | null = null;
  private busy = false;
  private idleWaiters: (() => void)[] = [];

  constructor(private readonly send: (value: T) => Promise<unknown>) {}

  push(value: T): void {
    this.pending = value;
    if (!this.busy) void this.pump();
  }

  get inFlight(): boolean {
    return this.busy;
  }

  /** Resolves once everything pushed so far has been sent and answered. */
  idle(): Promise<void> {
    if (!this.busy && this.pending === null) return Promise.resolve();
    return new Promise((resolve) => this.idleWaiters.push(resolve));
  }

  private async pump(): Promise<void> {
    this.busy = true;
    while (this.pending !== null) {
      const v = this.pending;
      this.pending = null;
      try {
        await this.send(v);
      } catch {
        // the reply handler reports errors; keep pumping
      }
    }
    this.busy = false;
    const waiters = this.idleWaiters;
    this.idleWaiters = [];
    for (const w of waiters) w();
  }
}
