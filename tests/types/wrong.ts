// Mistakes the declarations must catch (tests/types.test.mjs expects tsc to
// name each line marked `// error`). Never run.

import { Robot, readModel } from '../../web/pkg/puma560.js';
import { modelToScript } from '../../web/pkg/script.js';

export function wrong(robot: Robot): void {
  robot.fkine('qB'); // error: a joint vector, not a name
  const kind: 'spherical' = robot.joints()[0].kind; // error: revolute or prismatic
  robot.dof = 7; // error: read-only
  readModel({ links: [] }); // error: the model's JSON text
  modelToScript('{}', 'julia'); // error: python or matlab
  const label: string = robot.ikine([], [])[0].config; // error: null for a numeric solution
  Robot.model(5); // error: a model's name
  void label;
  void kind;
}
