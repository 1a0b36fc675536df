import { defineConfig } from 'vitest/config';
import { playwright } from '@vitest/browser-playwright';
import { findChromium, CHROMIUM_FLAGS } from './scripts/chromium.mjs';

const executablePath = findChromium() ?? '/usr/bin/chromium';

// One `vitest run` runs three projects:
//  - unit: the math core and the scene model in Node (fast, most of the tests);
//  - browser: rendering tests inside a real Chromium (WebGL via SwiftShader), never mocked;
//  - e2e: the production build served by `vite preview`, driven as a user would with Playwright.
export default defineConfig({
  test: {
    reporters: ['default', './tests/tooling/summary-reporter.ts'],
    projects: [
      {
        test: {
          name: 'unit',
          environment: 'node',
          include: [
            'tests/core/**/*.test.ts',
            'tests/sim/**/*.test.ts',
            'tests/tooling/**/*.test.ts',
            'tests/ui/**/*.test.ts',
          ],
        },
      },
      {
        // Pre-bundle every three.js module the app uses, so Vite never discovers one mid-run
        // (that reloads the test page and loads a second copy of three).
        optimizeDeps: {
          include: [
            'three',
            'three/addons/controls/OrbitControls.js',
            'three/addons/controls/TransformControls.js',
            'three/addons/lines/Line2.js',
            'three/addons/lines/LineGeometry.js',
            'three/addons/lines/LineMaterial.js',
            'three/addons/utils/BufferGeometryUtils.js',
            'valibot',
            'fast-check',
            // The Script panel's editor (tests/browser/ui/script).
            '@codemirror/commands',
            '@codemirror/language',
            '@codemirror/lint',
            '@codemirror/state',
            '@codemirror/view',
            '@lezer/highlight',
            '@lezer/lr',
          ],
        },
        test: {
          name: 'browser',
          testTimeout: 30_000,
          include: ['tests/browser/**/*.test.ts'],
          browser: {
            enabled: true,
            headless: true,
            provider: playwright({ launchOptions: { executablePath, args: CHROMIUM_FLAGS } }),
            instances: [{ browser: 'chromium' }],
            viewport: { width: 1000, height: 700 },
            screenshotFailures: false,
          },
        },
      },
      {
        test: {
          name: 'e2e',
          environment: 'node',
          include: ['tests/e2e/**/*.test.ts'],
          globalSetup: ['tests/e2e/global-setup.ts'],
          testTimeout: 60_000,
          hookTimeout: 120_000,
          fileParallelism: false,
        },
      },
    ],
  },
});
