/* programToScript and modelToScript (see script.js): a separate module, so that pages that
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

/**
 * A robot model of any serial arm (the model JSON `robot.toJson()` writes and the bundled
 * models use, as text or as a value) as the Robotics Toolbox's code: `"python"`
 * (`rtb.DHRobot([rtb.RevoluteDH(…), rtb.PrismaticMDH(…), …])` with its base, tool and named
 * configurations) or `"matlab"` (RTB 10, `SerialLink([Link(…)])`). Throws `BadLanguage` for
 * another language and `readModel`'s `Json` / `InvalidModel` errors (the field named).
 */
export function modelToScript(model: object | string, language: ScriptLanguage): string;
