/* programToScript (see script.js): a separate module, so that pages that
 * never export a script do not load it. */
import type { Program, Robot } from './puma560_bindings.js';

/** The languages programToScript writes. */
export type ScriptLanguage = 'python' | 'matlab';

/** `["python", "matlab"]`. */
export const SCRIPT_LANGUAGES: readonly ScriptLanguage[];

/** The optional third argument of programToScript. */
export interface ProgramScriptOptions {
  /** The robot whose model the script builds (default `Robot.puma560()`). */
  robot?: Robot;
  /** The sample step, s, as in `robot.planProgram(program, { dt })` (default 0.01). */
  dt?: number;
}

/**
 * A taught program (`puma-pendant-program` JSON, as an object or as text) as a
 * self-contained Robotics Toolbox script: `"python"` (roboticstoolbox-python)
 * or `"matlab"` (RTB 10). Run, it prints one line of JSON,
 * `{"t": [...], "q": [[q1, …, q6], ...]}`: the samples of
 * `robot.planProgram(program, { dt })`.
 *
 * The third argument is a Robot or `{ robot, dt }`. Throws an Error with
 * `kind: "BadLanguage"` (`given`, `known`) for another language, and the error
 * `robot.planProgram` throws (`kind: "InvalidProgram"`, …) for a program it
 * refuses.
 */
export function programToScript(
  program: Program | string,
  language: ScriptLanguage,
  options?: Robot | ProgramScriptOptions,
): string;
