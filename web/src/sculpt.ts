// Sculpting from the page: POST /api/sculpt jobs, followed until done. While a point is
// dragged every pointer move posts its target (one POST in flight, the newest target waits):
// the server's live session restarts from its current iterate and streams frames over the
// WebSocket; other operations stop the running job first (on the server).
import type { Client } from "./client";

export interface JobState {
  id: string;
  done: boolean;
  stopped: boolean;
  error: string | null;
  iterations?: number;
  energy?: number | null;
  violation?: number | null;
  gradient_norm?: number | null;
  paused?: boolean;
}

export interface SculptRequest {
  op: string;
  [key: string]: unknown;
}

export class Sculptor {
  private running: string | null = null;
  private pending: SculptRequest | null = null;
  private posting: Promise<void> | null = null;
  private polling: Promise<void> | null = null;
  /** The last request sent and its job id (browser tests read them). */
  last: { request: SculptRequest; job: string; sent: number; replied: number } | null = null;
  onState: (s: JobState) => void = () => {};
  onError: (message: string) => void = () => {};
  /** Called once nothing runs or waits any more (the page then shows the document). */
  onIdle: () => void = () => {};

  // The job's state (status line, done) is polled 4 times a second: the frames carry the
  // iterates. Polling every 60 ms cost the page's main thread a quarter of its time per
  // render (a fetch, JSON and a status-line relayout 16 times a second; bottle drag, 3
  // alternating runs: 45/43/39 -> 37/29/31 ms per render).
  constructor(private readonly client: Client, private readonly pollMs = 250) {}

  get busy(): boolean {
    return this.posting !== null || this.polling !== null || this.pending !== null;
  }

  get job(): string | null {
    return this.running;
  }

  /** Send ``request``: it replaces one still waiting for the POST in flight. */
  push(request: SculptRequest): void {
    this.pending = request;
    if (!this.posting) this.posting = this.post().finally(() => { this.posting = null; this.settle(); });
  }

  async stop(): Promise<void> {
    if (this.running) await this.client.http("POST", `/api/jobs/${this.running}/stop`);
  }

  async hold(resume: boolean): Promise<void> {
    if (!this.running) return;
    const r = await this.client.http("POST", `/api/jobs/${this.running}/${resume ? "resume" : "pause"}`);
    if (r.ok) this.onState((await r.json()) as JobState);
  }

  /** Resolves when nothing runs or waits. */
  async idle(): Promise<void> {
    while (this.posting || this.polling) await (this.posting ?? this.polling);
  }

  private settle(): void {
    if (!this.busy) this.onIdle();
  }

  private async post(): Promise<void> {
    while (this.pending) {
      const request = this.pending;
      this.pending = null;
      const sent = performance.now();
      const r = await this.client.http("POST", "/api/sculpt", JSON.stringify(request));
      const body = await r.json();
      if (!r.ok) {
        this.onError(body.error ?? `sculpt refused (${r.status})`);
        continue;
      }
      this.running = body.job as string;
      this.last = { request, job: this.running, sent, replied: performance.now() };
      if (!this.polling) this.polling = this.poll().finally(() => { this.polling = null; this.settle(); });
    }
  }

  private async poll(): Promise<void> {
    for (;;) {
      const id = this.running;
      if (id === null) return;
      const s = (await (await this.client.http("GET", `/api/jobs/${id}`)).json()) as JobState;
      if (id === this.running) this.onState(s);
      if (s.done) {
        if (s.error) this.onError(s.error);
        if (id === this.running && !this.posting && !this.pending) {
          this.running = null;
          return;
        }
        if (id === this.running) await (this.posting ?? Promise.resolve());
        continue;
      }
      await new Promise((res) => setTimeout(res, this.pollMs));
    }
  }
}
