// A small client of the Foxglove WebSocket protocol (foxglove.websocket.v1):
// it learns the channels from "advertise", subscribes to the topics it was
// asked for, and hands out Message Data (opcode 0x01) and Time (0x02)
// frames. It connects again when the server goes away.
export const SUBPROTOCOL = "foxglove.websocket.v1";

const RECONNECT_MS = 1000;

export class FoxgloveConnection {
  // handlers: onMessage(topic, logTimeNs: BigInt, bytes: Uint8Array),
  // onTime(ns: BigInt), onStatus(level, text), onState(connected: boolean)
  constructor(url, topics, handlers) {
    this.url = url;
    this.topics = new Set(topics);
    this.handlers = handlers;
    this.nextSubscription = 1;
    this.closed = false;
    this.connect();
  }

  connect() {
    this.channels = new Map();       // channel id -> channel
    this.subscriptions = new Map();  // subscription id -> topic
    this.subscribedChannels = new Set();
    this.ws = new WebSocket(this.url, [SUBPROTOCOL]);
    this.ws.binaryType = "arraybuffer";
    this.ws.onopen = () => this.handlers.onState?.(true);
    this.ws.onclose = () => {
      this.handlers.onState?.(false);
      if (!this.closed) setTimeout(() => this.connect(), RECONNECT_MS);
    };
    this.ws.onmessage = (event) => {
      if (typeof event.data === "string") this.onText(JSON.parse(event.data));
      else this.onBinary(event.data);
    };
  }

  close() {
    this.closed = true;
    this.ws.close();
  }

  onText(msg) {
    if (msg.op === "advertise") {
      const wanted = [];
      for (const channel of msg.channels) {
        this.channels.set(channel.id, channel);
        if (this.topics.has(channel.topic) && !this.subscribedChannels.has(channel.id)) {
          const id = this.nextSubscription++;
          this.subscriptions.set(id, channel.topic);
          this.subscribedChannels.add(channel.id);
          wanted.push({ id, channelId: channel.id });
        }
      }
      if (wanted.length) this.ws.send(JSON.stringify({ op: "subscribe", subscriptions: wanted }));
    } else if (msg.op === "unadvertise") {
      for (const id of msg.channelIds) {
        this.channels.delete(id);
        this.subscribedChannels.delete(id);
      }
    } else if (msg.op === "status") {
      this.handlers.onStatus?.(msg.level, msg.message);
    }
  }

  onBinary(buffer) {
    const view = new DataView(buffer);
    const opcode = view.getUint8(0);
    if (opcode === 0x01) {
      const topic = this.subscriptions.get(view.getUint32(1, true));
      if (topic === undefined) return;
      this.handlers.onMessage(topic, view.getBigUint64(5, true), new Uint8Array(buffer, 13));
    } else if (opcode === 0x02) {
      this.handlers.onTime?.(view.getBigUint64(1, true));
    }
  }
}
