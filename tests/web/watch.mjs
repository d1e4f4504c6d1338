// A stand-in for a browser on the live page, for bench/live_view_cost.sh:
// connects to ws://127.0.0.1:PORT/ws as soon as the server listens (retrying
// until then) and reads every update until the run ends; prints the counts.
//   node watch.mjs PORT
import { requirePackages } from "./monocle_process.mjs";

requirePackages("ws");
const { default: WebSocket } = await import("ws");
const port = process.argv[2];
let texts = 0;
let pictures = 0;
let connected = false;
const connect = () => {
  const socket = new WebSocket(`ws://127.0.0.1:${port}/ws`);
  socket.on("open", () => { connected = true; });
  socket.on("message", (data, binary) => { if (binary) ++pictures; else ++texts; });
  socket.on("error", () => {});
  socket.on("close", () => {
    if (!connected) { setTimeout(connect, 5); return; }
    console.log(`watch: ${texts} updates, ${pictures} pictures`);
  });
};
connect();
