// The JavaScript check `cargo xtask test` runs: eslint's recommended rules
// (undefined names, unused variables, unreachable code…) over the page's
// modules and the JS tests. Patterns are relative to this file; eslint runs
// from the repository root with `--config tests/e2e/eslint.config.js`.
import js from '@eslint/js';
import globals from 'globals';

// `const { a, ...rest } = x` names `a` to leave it out of `rest`.
const rules = { ...js.configs.recommended.rules, 'no-unused-vars': ['error', { ignoreRestSiblings: true }] };

export default [
  {
    files: ['../../web/js/**/*.js', '../../tests/bench/**/*.js'],
    rules,
    languageOptions: {
      ecmaVersion: 2024,
      sourceType: 'module',
      globals: { ...globals.browser, ...globals.worker },
    },
  },
  {
    files: ['../../tests/web/**/*.js', '**/*.js', '**/*.mjs'],
    rules,
    languageOptions: {
      ecmaVersion: 2024,
      sourceType: 'module',
      globals: { ...globals.node, ...globals.browser },
    },
  },
];
