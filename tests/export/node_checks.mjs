// What the node export checks share: their command line, an npm package
// from tests/web/node_modules (a ctest skip, exit 77, when it is missing),
// and a count of passed and failed checks closed by the plain
// "N passed, N failed" line.
import { createRequire } from 'node:module';
import path from 'node:path';

export function arg(name) {
  const at = process.argv.indexOf(name);
  if (at < 0 || at + 1 >= process.argv.length) throw new Error(`missing ${name}`);
  return process.argv[at + 1];
}

export function require_or_skip(modules, name) {
  try {
    return createRequire(path.resolve(modules, 'package.json'))(name);
  } catch (error) {
    console.log(`skip: ${name} is not installed under ${modules} (${error.message})`);
    process.exit(77);
  }
}

export class Checks {
  passed = 0;
  failed = 0;

  check(ok, what) {
    if (ok) {
      this.passed += 1;
    } else {
      this.failed += 1;
      console.log(`FAIL ${what}`);
    }
  }

  finish() {
    console.log(`${this.passed} passed, ${this.failed} failed`);
    process.exit(this.failed === 0 ? 0 : 1);
  }
}
