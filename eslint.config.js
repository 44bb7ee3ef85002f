// ESLint for the bench's browser code and its unit tests (npm run lint).
import js from "@eslint/js";
import globals from "globals";

export default [
  {ignores: ["app/bench/dist/**", "node_modules/**"]},
  js.configs.recommended,
  {
    files: ["app/bench/js/**/*.js"],
    languageOptions: {ecmaVersion: 2022, sourceType: "module", globals: globals.browser},
    rules: {"no-unused-vars": ["error", {argsIgnorePattern: "^_"}], eqeqeq: ["error", "smart"], "prefer-const": "error"},
  },
  {
    files: ["tests/js/**/*.js", "tests/js/**/*.mjs", "eslint.config.js"],
    languageOptions: {ecmaVersion: 2022, sourceType: "module", globals: globals.node},
    rules: {eqeqeq: ["error", "smart"], "prefer-const": "error"},
  },
];
