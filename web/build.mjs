// Build of the lab page: bundles src/main.ts (three.js included) into
// ../src/gnurbs/lab/static/ with index.html and lab.css. Deterministic: same inputs and
// lockfile give the same bytes (no timestamps, no absolute paths, no source maps).
// `node build.mjs --tests` bundles test/*.test.ts to .test-out/ for `node --test`.
import { build } from "esbuild";
import { copyFileSync, mkdirSync, readdirSync, rmSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const out = join(here, "..", "src", "gnurbs", "lab", "static");

if (process.argv.includes("--tests")) {
  const dir = join(here, ".test-out");
  rmSync(dir, { recursive: true, force: true });
  const tests = readdirSync(join(here, "test")).filter((f) => f.endsWith(".test.ts"));
  await build({
    entryPoints: tests.map((f) => join(here, "test", f)),
    bundle: true,
    platform: "node",
    format: "esm",
    outdir: dir,
    outExtension: { ".js": ".mjs" },
    logLevel: "warning",
  });
} else {
  mkdirSync(out, { recursive: true });
  await build({
    entryPoints: [join(here, "src", "main.ts")],
    bundle: true,
    minify: true,
    format: "iife",
    target: "es2020",
    legalComments: "none",
    charset: "utf8",
    outfile: join(out, "lab.js"),
    logLevel: "warning",
  });
  copyFileSync(join(here, "src", "index.html"), join(out, "index.html"));
  copyFileSync(join(here, "src", "lab.css"), join(out, "lab.css"));
}
