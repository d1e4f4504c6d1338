// Shared by the live view's tests: starts the real `monocle run --serve` on a
// free loopback port, finds the page's address on its stderr, and makes sure
// the process is gone whatever way the test ends.
import { spawn } from "node:child_process";
import { createRequire } from "node:module";

// A clear message instead of a module-not-found trace when the packages were
// never installed (they are installed once, not at test time).
export function requirePackages(...names) {
  const require = createRequire(import.meta.url);
  for (const name of names) {
    try {
      require.resolve(name);
    } catch {
      fail(`npm package '${name}' is missing in tests/web/node_modules: run tools/install-deps.sh (it runs 'npm ci' in tests/web)`);
    }
  }
}

export function fail(message) {
  console.error(`FAIL: ${message}`);
  process.exit(1);
}

// Ends the test with a failure if it has not finished after `seconds`
// (a hung server must not hang the suite).
export function failAfter(seconds, what) {
  setTimeout(() => fail(`${what} did not happen within ${seconds} s`), seconds * 1000).unref();
}

// argv: <monocle> <source dir> <plugin dir> [extra run arguments...]
export function startMonocle(argv, extra = []) {
  const [host, sourceDir, plugins] = argv;
  if (!host || !sourceDir || !plugins) fail("usage: <test>.mjs <monocle> <source dir> <plugin dir>");
  const sample = `${sourceDir}/tests/data/sample`;
  const args = ["run", "--config", `${sourceDir}/config/ontology.yaml`, "--source", `${sample}/video.avi`,
    "--imu", `${sample}/imu.csv`, "--plugin-path", plugins, "--out", "/dev/null", "--serve", "127.0.0.1:0",
    "--realtime", "--quiet", ...extra];
  const child = spawn(host, args, { stdio: ["ignore", "ignore", "pipe"] });
  let stderr = "";
  const kill = () => { if (child.exitCode === null && child.signalCode === null) child.kill("SIGKILL"); };
  process.on("exit", kill);
  for (const signal of ["SIGINT", "SIGTERM"]) process.on(signal, () => { kill(); process.exit(1); });
  const exited = new Promise((resolve) => child.on("exit", (code, signal) => resolve({ code, signal, stderr })));
  const url = new Promise((resolve, reject) => {
    child.stderr.on("data", (chunk) => {
      stderr += chunk;
      const found = /live view at (http:\/\/[^ ]+\/)/.exec(stderr);
      if (found) resolve(found[1]);
    });
    exited.then(({ code }) => reject(new Error(`monocle exited (${code}) before serving; stderr:\n${stderr}`)));
  });
  return { url, exited, kill };
}
