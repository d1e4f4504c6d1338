// Foxglove's own client library (npm @foxglove/ws-protocol) connects to a
// running `monocle run --serve`, subscribes to the advertised channels and
// gets decisions (JSON) and an overlay picture (foxglove.CompressedImage,
// a JPEG in base64) in Message Data frames.
//   node foxglove_client.test.mjs <monocle> <source dir> <plugin dir>
import { fail, failAfter, requirePackages, startMonocle } from "./monocle_process.mjs";

requirePackages("@foxglove/ws-protocol", "ws");
// CommonJS: its named exports are on the default export.
const { FoxgloveClient } = (await import("@foxglove/ws-protocol")).default;
const { default: WebSocket } = await import("ws");

failAfter(60, "decisions and a picture over the Foxglove protocol");
const monocle = startMonocle(process.argv.slice(2));
const url = (await monocle.url.catch((error) => fail(error.message))).replace("http://", "ws://");

const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const topics = new Map();  // subscription id -> topic
let serverName = null;
const decisions = [];
let image = null;

const done = new Promise((resolve) => {
  client.on("serverInfo", (info) => { serverName = info.name; });
  client.on("advertise", (channels) => {
    for (const channel of channels) {
      if (channel.topic === "/monocle/decision" || channel.topic === "/monocle/image") {
        topics.set(client.subscribe(channel.id), channel);
      }
    }
  });
  client.on("message", ({ subscriptionId, data }) => {
    const channel = topics.get(subscriptionId);
    if (!channel) fail(`a message for subscription ${subscriptionId}, which was never made`);
    const payload = JSON.parse(new TextDecoder().decode(data));
    if (channel.topic === "/monocle/decision") {
      decisions.push(payload);
    } else if (image === null && channel.topic === "/monocle/image") {
      image = payload;
      // One is enough (the server handles unsubscribe; one already on its
      // way may still arrive, and is ignored).
      client.unsubscribe(subscriptionId);
    }
    if (decisions.length >= 5 && image !== null) resolve();
  });
  client.on("error", (error) => fail(`Foxglove client: ${error.message ?? error}`));
});
await done;

if (serverName !== "monocle") fail(`serverInfo named '${serverName}', expected 'monocle'`);
const channels = [...topics.values()];
const decisionChannel = channels.find((channel) => channel.topic === "/monocle/decision");
const imageChannel = channels.find((channel) => channel.topic === "/monocle/image");
if (!decisionChannel || decisionChannel.encoding !== "json" || decisionChannel.schemaEncoding !== "jsonschema")
  fail(`/monocle/decision advertised as ${JSON.stringify(decisionChannel)}`);
JSON.parse(decisionChannel.schema);
if (!imageChannel || imageChannel.schemaName !== "foxglove.CompressedImage" || imageChannel.encoding !== "json")
  fail(`/monocle/image advertised as ${JSON.stringify(imageChannel)}`);

for (const decision of decisions) {
  if (typeof decision.frame !== "number" || typeof decision.obstacle !== "boolean" || !Array.isArray(decision.agents))
    fail(`a decision without frame, obstacle and agents: ${JSON.stringify(decision)}`);
}
const frames = decisions.map((decision) => decision.frame);
if (frames.some((frame, i) => i > 0 && frame <= frames[i - 1])) fail(`decisions out of order: ${frames}`);

if (image.format !== "jpeg" || typeof image.timestamp?.sec !== "number") fail(`image fields: ${Object.keys(image)}`);
const jpeg = Buffer.from(image.data, "base64");
if (jpeg.length < 1000 || jpeg[0] !== 0xff || jpeg[1] !== 0xd8) fail(`image data is not a JPEG (${jpeg.length} bytes)`);

client.close();
const { code, stderr } = await monocle.exited;
if (code !== 0) fail(`monocle exited ${code}; stderr:\n${stderr}`);
console.log(`ok: ${decisions.length} decisions (frames ${frames[0]}..${frames.at(-1)}), a ${jpeg.length}-byte JPEG`);
