// A typed example of the JS API (web/pkg/*.d.ts), checked by `tsc --noEmit` in
// tests/types.test.mjs: the declarations say what the module does, so a course
// page in TypeScript gets its mistakes from the compiler. Never run.

import init, { Robot, readModel, jtraj, colon, type IkSolution, type JointInfo, type Program, type ProgramCheck } from '../../web/pkg/puma560.js';
import { modelToScript, programToScript, SCRIPT_LANGUAGES, type ScriptLanguage } from '../../web/pkg/script.js';

export async function example(wasm: BufferSource, ur5Json: string): Promise<string[]> {
  await init({ module_or_path: wasm });
  const robot = Robot.puma560();
  const dof: number = robot.dof;
  const joints: JointInfo[] = robot.joints();
  const kinds: Array<'revolute' | 'prismatic'> = joints.map((j) => j.kind);
  const units: Array<'rad' | 'm'> = joints.map((j) => j.unit);
  const qB: Float64Array = robot.named('qB');
  const T: Float64Array = robot.fkine(qB);
  const solutions: IkSolution[] = robot.ikine(T, robot.named('qA'));
  // the closed form labels its solutions; a numeric solution's config is null
  const first: string = solutions[0].config ?? 'numeric';
  const ur5: Robot = Robot.model('ur5');
  const names: string[] = Robot.models();
  const solver: string = ur5.ikSolver;
  const measure: number = ur5.minSingularValue(ur5.named('qz'));
  const numeric: IkSolution[] = ur5.ikine(ur5.fkine(ur5.named('qz')), ur5.named('qz'));
  const label: string | null = numeric[0].config;
  ur5.free();
  const path = jtraj(robot.named('qA'), qB, colon(0.056, 2));
  const samples: number = path.n;
  const jog = robot.jog(qB, [0.01, 0, 0, 0, 0, 0], 'world');
  const stopped: string | undefined = jog.stoppedBy?.kind;
  const program: Program = {
    format: 'puma-pendant-program',
    version: 1,
    robot: 'puma560',
    points: [{ name: 'P1', q: [0, 0, 0, 0, 0, 0] }, { name: 'P2', q: [1, 0, -1, 0, 0, 0] }],
    start: 'P1',
    moves: [{ type: 'MoveJ', to: 'P2', duration: 2 }],
  };
  const form: ProgramCheck = robot.validateProgram(program);
  const check: ProgramCheck = robot.checkProgram(JSON.stringify(program), { dt: 0.01 });
  const languages: readonly ScriptLanguage[] = SCRIPT_LANGUAGES;
  const script: string = programToScript(program, languages[0], { robot, dt: 0.01 });
  const model: string = readModel(ur5Json);
  const code: string = modelToScript(JSON.parse(model) as object, 'matlab');
  robot.free();
  return [String(dof), kinds.join(), units.join(), first, names.join(), solver, String(measure), String(label), String(samples), stopped ?? '', String(form.ok && check.ok), script, code];
}
