// The page's link to the server: a WebSocket for edits (request ids, replies in order),
// fetch() with the token header for the HTTP contract.
import type { Reply } from "./types";

export class Client {
  private ws: WebSocket | null = null;
  private nextId = 1;
  private waiting = new Map<number, (r: Reply) => void>();
  private opened: Promise<void> | null = null;
  onChanged: (version: number) => void = () => {};
  /** Messages the server pushes besides replies and changes: sculpting frames, warm-up. */
  onPush: (message: { type: string; [key: string]: unknown }) => void = () => {};

  constructor(private readonly token: string) {}

  connect(): Promise<void> {
    if (this.opened) return this.opened;
    const url = new URL("/ws", location.href);
    url.protocol = location.protocol === "https:" ? "wss:" : "ws:";
    url.search = `?token=${encodeURIComponent(this.token)}`;
    const ws = new WebSocket(url.toString());
    this.ws = ws;
    this.opened = new Promise((resolve, reject) => {
      ws.onopen = () => resolve();
      ws.onerror = () => reject(new Error("WebSocket failed"));
    });
    ws.onmessage = (ev) => {
      const msg = JSON.parse(String(ev.data));
      if (msg.type === "changed") this.onChanged(msg.version);
      else if (msg.type === "frame" || msg.type === "warmup") this.onPush(msg);
      else if (msg.type === "reply" && typeof msg.id === "number") {
        const done = this.waiting.get(msg.id);
        this.waiting.delete(msg.id);
        done?.(msg as Reply);
      }
    };
    ws.onclose = () => {
      this.opened = null;
      for (const done of this.waiting.values()) done({ type: "reply", id: null, ok: false, error: "connection closed" });
      this.waiting.clear();
    };
    return this.opened;
  }

  async send(op: string, args: object, view: object): Promise<Reply> {
    await this.connect();
    const id = this.nextId++;
    return new Promise((resolve) => {
      this.waiting.set(id, resolve);
      this.ws!.send(JSON.stringify({ id, op, args, view }));
    });
  }

  async http(method: string, path: string, body?: string): Promise<Response> {
    return fetch(path, { method, body, headers: { "X-Gnurbs-Token": this.token } });
  }
}
