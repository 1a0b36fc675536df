// Runs before `npm test`: the browser tests need a real Chromium. If none is found and this is a
// Debian-like machine where we are root, install Debian's `chromium` package (saying so);
// otherwise stop with the command to run.
import { execSync } from 'node:child_process';
import { findChromium } from './chromium.mjs';

const found = findChromium();
if (found) {
  process.exit(0);
}
const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
let hasApt = false;
try {
  execSync('command -v apt-get', { stdio: 'ignore' });
  hasApt = true;
} catch {
  hasApt = false;
}
if (isRoot && hasApt) {
  console.log(
    'Motion Lab: no Chromium found; installing Debian\'s "chromium" package for the browser tests (apt-get)...',
  );
  execSync('apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium', {
    stdio: 'inherit',
    shell: '/bin/bash',
  });
  if (findChromium()) {
    console.log('Motion Lab: Chromium installed.');
    process.exit(0);
  }
}
console.error(
  'Motion Lab: the browser tests need Chromium and none was found.\n' +
    '  Install it with:  sudo apt-get install chromium\n' +
    '  or point CHROMIUM_PATH at a Chromium or Chrome binary.',
);
process.exit(1);
