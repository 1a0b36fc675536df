// ESLint flat config. The layer rules here are the project's architecture made executable:
// core (math) -> sim (scene model, time, evaluation, edits, derived drawable data) -> scene
// (three.js) and ui (DOM), which are siblings: both read sim and core, neither imports the other,
// and app wires them. tests/tooling/layers.test.ts checks the same rules on the source text.
import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

const noThree = {
  group: ['three', 'three/*'],
  message: 'src/core, src/sim and src/ui are plain TypeScript: three.js lives in src/scene only.',
};
// Up to four folders deep (src/<layer>/<topic>/<sub>/file.ts reaching another layer).
const toLayers = (layers, message) => ({
  group: layers.flatMap((l) => [1, 2, 3, 4].map((depth) => `${'../'.repeat(depth)}${l}/*`)),
  message,
});
const upward = (layers) =>
  toLayers(
    layers,
    'Layers point one way: core -> sim -> scene/ui -> app. Nothing below imports from above.',
  );
const sibling = (layer) =>
  toLayers(
    [layer],
    'src/scene (three.js) and src/ui (DOM) are siblings: neither imports the other. Shared data ' +
      '(colours, paths, edits) lives in src/sim; src/app wires the two.',
  );
// The math of the lecture lives in src/core, with its doc comments, tolerances and tests; the DOM
// layer only formats and lays out. (src/sim and src/scene keep some: sample scenes, the script
// language's functions, three.js geometry.)
const noMathInUi = [
  'sin',
  'cos',
  'tan',
  'asin',
  'acos',
  'atan',
  'atan2',
  'exp',
  'expm1',
  'log',
  'log1p',
  'log2',
  'hypot',
  'cbrt',
  'pow',
  'sinh',
  'cosh',
  'tanh',
].map((property) => ({
  object: 'Math',
  property,
  message: 'Math above the core: put the routine in src/core (documented and tested) and call it.',
}));

export default tseslint.config(
  { ignores: ['dist/**', 'node_modules/**', 'bench/results/**', 'coverage/**'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': [
        'error',
        { argsIgnorePattern: '^_', varsIgnorePattern: '^_' },
      ],
      'no-constant-condition': ['error', { checkLoops: false }],
    },
  },
  {
    files: ['src/core/**/*.ts'],
    languageOptions: { globals: {} },
    rules: {
      'no-restricted-imports': [
        'error',
        { patterns: [noThree, upward(['sim', 'scene', 'ui', 'app'])] },
      ],
      'no-restricted-globals': [
        'error',
        ...[
          'window',
          'document',
          'navigator',
          'localStorage',
          'location',
          'HTMLElement',
          'requestAnimationFrame',
          'performance',
          'console',
        ].map((name) => ({ name, message: 'src/core touches no DOM, host or I/O global.' })),
      ],
    },
  },
  {
    files: ['src/sim/**/*.ts'],
    rules: {
      'no-restricted-imports': ['error', { patterns: [noThree, upward(['scene', 'ui', 'app'])] }],
    },
  },
  {
    files: ['src/scene/**/*.ts'],
    rules: {
      'no-restricted-imports': ['error', { patterns: [sibling('ui'), upward(['app'])] }],
    },
  },
  {
    files: ['src/ui/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        { patterns: [noThree, sibling('scene'), upward(['app'])] },
      ],
      'no-restricted-properties': ['error', ...noMathInUi],
    },
  },
  // A panel is a view model plus a thin DOM part (issue 9): no function in src/ui longer than
  // ~150 lines. The three below are still single closures and are to be split the same way.
  {
    files: ['src/ui/**/*.ts'],
    rules: {
      'max-lines-per-function': ['error', { max: 150, skipBlankLines: true, skipComments: true }],
    },
  },
);
