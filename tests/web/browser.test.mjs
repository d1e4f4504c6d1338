// The live page in a real browser: Debian's chromium, headless, driven by
// playwright-core (which never downloads a browser of its own). The page
// loads from a running `monocle run --serve`, shows an overlay picture and
// its decision text changes; a screenshot is kept as a test artefact.
//   node browser.test.mjs <monocle> <source dir> <plugin dir> <screenshot.png>
import { mkdtempSync, rmSync } from "node:fs";
import { existsSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fail, failAfter, requirePackages, startMonocle } from "./monocle_process.mjs";

const chromium = "/usr/bin/chromium";
requirePackages("playwright-core");
if (!existsSync(chromium)) fail(`${chromium} is missing: run tools/install-deps.sh (Debian package chromium)`);
const screenshot = process.argv[5];
if (!screenshot) fail("usage: browser.test.mjs <monocle> <source dir> <plugin dir> <screenshot.png>");
const { chromium: playwright } = (await import("playwright-core")).default;

failAfter(90, "the page showing a picture and a changing decision");
const profile = mkdtempSync(join(tmpdir(), "monocle-chromium-"));
process.on("exit", () => rmSync(profile, { recursive: true, force: true }));

// The browser first: it takes longer to start than the run's first frames.
const browser = await playwright.launchPersistentContext(profile, {
  executablePath: chromium,
  headless: true,
  viewport: { width: 1200, height: 960 },
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
    "--disable-component-update", "--disable-sync"],
});
process.on("exit", () => { browser.close().catch(() => {}); });
const monocle = startMonocle(process.argv.slice(2));
const url = await monocle.url.catch((error) => fail(error.message));

const page = browser.pages()[0] ?? (await browser.newPage());
const pageErrors = [];
page.on("pageerror", (error) => pageErrors.push(error.message));
await page.goto(url);

// A picture: the image element decoded a JPEG.
await page.waitForFunction(() => document.getElementById("overlay").naturalWidth > 0, null, { timeout: 30000 });
// The decision text shows a frame, then another one.
await page.waitForFunction(() => /^frame \d+/.test(document.getElementById("decision").textContent), null,
  { timeout: 30000 });
const first = await page.textContent("#decision");
await page.waitForFunction((before) => document.getElementById("decision").textContent !== before, first,
  { timeout: 30000 });
const second = await page.textContent("#decision");
const width = await page.evaluate(() => document.getElementById("overlay").naturalWidth);
const messages = await page.evaluate(() => document.getElementById("messages").childElementCount);
const frames = Number(await page.textContent("#frames"));
// Let the chart and the list fill a little for the picture kept.
await page.waitForFunction(() => Number(document.getElementById("frames").textContent) >= 60, null,
  { timeout: 30000 }).catch(() => {});
await page.screenshot({ path: screenshot });

if (pageErrors.length > 0) fail(`the page threw: ${pageErrors.join("; ")}`);
if (messages === 0) fail("the message space list stayed empty");
if (!(frames > 0)) fail(`the frames counter shows '${frames}'`);
await browser.close();
const { code, stderr } = await monocle.exited;
if (code !== 0) fail(`monocle exited ${code}; stderr:\n${stderr}`);
console.log(`ok: a ${width}-pixel-wide picture, decision '${first}' then '${second}', ${messages} messages; ${screenshot}`);
