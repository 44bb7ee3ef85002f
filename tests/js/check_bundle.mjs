// Whether the checked-in bundle (app/bench/dist/bench.js, what Panel serves) is what the sources build to now:
// builds them again with esbuild's JS API, with the options of package.json's `build` script, into a temp file
// and compares the two byte for byte.  Exits 1, naming the fix, if they differ (npm run check-bundle).
import {mkdtempSync, readFileSync, rmSync} from "node:fs";
import {tmpdir} from "node:os";
import {join} from "node:path";
import {fileURLToPath} from "node:url";
import process from "node:process";

import {build} from "esbuild";

const root = fileURLToPath(new URL("../../", import.meta.url));

/**
 * esbuild's API options of a command line `esbuild <entry>... --flag --name=value`: the flags are the API's in
 * kebab case (--legal-comments=none is legalComments: "none"), so the script stays the one source of them.
 */
function buildOptions(script) {
  const [command, ...words] = script.trim().split(/\s+/);
  if (command !== "esbuild") throw new Error(`package.json's build script is not one esbuild command: ${script}`);
  const options = {entryPoints: []};
  for (const word of words) {
    if (!word.startsWith("--")) {
      options.entryPoints.push(word);
      continue;
    }
    const [flag, ...value] = word.slice(2).split("=");
    const name = flag.replace(/-([a-z])/g, (_, letter) => letter.toUpperCase());
    options[name] = value.length > 0 ? value.join("=") : true;
  }
  return options;
}

const script = JSON.parse(readFileSync(join(root, "package.json"), "utf8")).scripts.build;
const {outfile: checkedIn, ...options} = buildOptions(script);
const scratch = mkdtempSync(join(tmpdir(), "bench-bundle-"));
try {
  const outfile = join(scratch, "bench.js");
  // The paths in the bundle's comments are relative to the working directory: the root, as for npm run build.
  await build({...options, absWorkingDir: root, outfile, logLevel: "warning"});
  if (!readFileSync(outfile).equals(readFileSync(join(root, checkedIn)))) {
    console.error(`${checkedIn} is not what app/bench/js builds to now: run \`npm run build\` and commit it.`);
    process.exitCode = 1;
  } else {
    console.log(`${checkedIn} is up to date with app/bench/js.`);
  }
} finally {
  rmSync(scratch, {recursive: true, force: true});
}
