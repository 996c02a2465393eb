// Sculpting from the page: POST /api/sculpt jobs, polled until done; while a surface point is
// dragged only the newest target waits (a running job is stopped when a newer target comes,
// its last iterate becomes the document), and the last target of a drag always runs to the end.
import type { Client } from "./client";

export interface JobState {
  id: string;
  done: boolean;
  stopped: boolean;
  error: string | null;
  iterations?: number;
  energy?: number | null;
  violation?: number | null;
}

export interface SculptRequest {
  op: string;
  [key: string]: unknown;
}

export class Sculptor {
  private running: string | null = null;
  private pending: SculptRequest | null = null;
  private pendingFinal = false;
  private loop: Promise<void> | null = null;
  /** The last request sent and its job id (browser tests read them). */
  last: { request: SculptRequest; job: string } | null = null;
  onState: (s: JobState) => void = () => {};
  onError: (message: string) => void = () => {};

  constructor(private readonly client: Client, private readonly pollMs = 40) {}

  get busy(): boolean {
    return this.loop !== null;
  }

  get job(): string | null {
    return this.running;
  }

  /** Queue ``request``: it replaces a waiting one; a running non-final job is stopped. */
  push(request: SculptRequest, final = true): void {
    this.pending = request;
    this.pendingFinal = final;
    if (this.running && !this.runningFinal) void this.stop();
    if (!this.loop) this.loop = this.drain().finally(() => { this.loop = null; });
  }

  private runningFinal = false;

  async stop(): Promise<void> {
    if (this.running) await this.client.http("POST", `/api/jobs/${this.running}/stop`);
  }

  /** Resolves when nothing runs or waits. */
  async idle(): Promise<void> {
    while (this.loop) await this.loop;
  }

  private async drain(): Promise<void> {
    while (this.pending) {
      const request = this.pending;
      this.runningFinal = this.pendingFinal;
      this.pending = null;
      const r = await this.client.http("POST", "/api/sculpt", JSON.stringify(request));
      const body = await r.json();
      if (!r.ok) {
        this.onError(body.error ?? `sculpt refused (${r.status})`);
        continue;
      }
      this.running = body.job as string;
      this.last = { request, job: this.running };
      for (;;) {
        const s = (await (await this.client.http("GET", `/api/jobs/${this.running}`)).json()) as JobState;
        this.onState(s);
        if (s.done) {
          if (s.error) this.onError(s.error);
          break;
        }
        await new Promise((res) => setTimeout(res, this.pollMs));
      }
      this.running = null;
    }
  }
}
