// ESLint flat config. The layer rules here are the project's architecture made executable:
// core (math) -> sim (scene model, time, evaluation) -> scene (three.js) and ui.
import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

const noThree = {
  group: ['three', 'three/*'],
  message: 'src/core and src/sim are plain TypeScript: three.js lives in src/scene only.',
};
const upward = (layers) => ({
  group: layers.flatMap((l) => [`../${l}/*`, `../../${l}/*`, `../../../${l}/*`]),
  message: 'Layers point one way: core -> sim -> scene/ui. Nothing below imports from above.',
});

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
      'no-restricted-imports': ['error', { patterns: [noThree, upward(['sim', 'scene', 'ui'])] }],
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
      'no-restricted-imports': ['error', { patterns: [noThree, upward(['scene', 'ui'])] }],
    },
  },
  {
    files: ['src/scene/**/*.ts'],
    rules: { 'no-restricted-imports': ['error', { patterns: [upward(['ui', 'app'])] }] },
  },
);
