// The arms the page offers: the paper's two tables (ids "used" and "printed", as its links have
// always named them), then the Robotics Toolbox's 24 DH models by their toolbox names ("ur5",
// "panda", …). Each is read from the module's own JSON (Robot.modelJson: its name and its
// joints' kinds), and a robot is built (about 1 ms) only when it is chosen.

import { Robot } from '../pkg/puma560.js';
import { t } from '../i18n/index.js';

/** The page's ids of the paper's two tables, and the module's names for them. */
const PAPER = Object.freeze({ used: 'table1', printed: 'table1AsPrinted' });

/**
 * One arm the page offers: `id` (the `model=` value), `module` (its Robot.models() name),
 * `group` ("paper" or "toolbox"), `name` (the model's own), `kinds` (one per joint,
 * "revolute" or "prismatic") and `label` in the page's language.
 * @typedef {{id: string, module: string, group: 'paper'|'toolbox', name: string, kinds: string[], label: string}} ModelInfo
 */

let catalogue = null;
/** The table being edited (dhEditor.js), as a model the page offers: id "edited". */
let edited = null;

/** Every arm the page offers, the paper's first. */
export function models() {
  catalogue ??= Robot.models().map((module) => {
    const id = Object.keys(PAPER).find((k) => PAPER[k] === module) ?? module;
    const model = JSON.parse(Robot.modelJson(module));
    const kinds = model.links.map((l) => l.kind ?? 'revolute');
    const group = id === module ? 'toolbox' : 'paper';
    return Object.freeze({
      id,
      module,
      group,
      name: model.name,
      kinds: Object.freeze(kinds),
      get label() {
        return group === 'paper' ? t(`presets.model.${id}`) : t('presets.model.toolbox', { name: model.name, n: kinds.length });
      },
    });
  });
  return catalogue;
}

/** The kinds of `robot`'s joints, in order: "revolute" or "prismatic" each. */
export function jointKinds(robot) {
  return robot.joints().map((j) => j.kind);
}

/** The arm with page id `id` (the edited table's is "edited"), or null. */
export function modelInfo(id) {
  if (id === 'edited') return edited;
  return models().find((m) => m.id === id) ?? null;
}

/** Records the edited table's model (its `name`, its joints' `kinds`, its JSON): the page's arm "edited". */
export function setEditedModel({ name, kinds, json }) {
  edited = Object.freeze({
    id: 'edited',
    module: null,
    group: 'edited',
    json,
    name,
    kinds: Object.freeze([...kinds]),
    get label() {
      return t('presets.model.edited', { name, n: kinds.length });
    },
  });
  return edited;
}

/**
 * The `robot` a program taught on the arm with page id `id` names: "puma560" for the paper's
 * tables (as every program has said), `toolbox:<id>` for a toolbox arm (its Puma560 is another
 * model than Table 1, so not "puma560").
 */
export function programRobot(id) {
  if (id === 'edited') return 'edited';
  return modelInfo(id)?.group === 'paper' ? 'puma560' : `toolbox:${id}`;
}

/** The arm a program's `robot` names, in words (its label, or the name itself when unknown). */
export function programRobotLabel(name) {
  const id = name === 'puma560' ? 'used' : String(name).replace(/^toolbox:/, '');
  return (programRobot(id) === name && modelInfo(id)?.label) || String(name);
}

/** A new Robot of the arm with page id `id` (the caller frees it). Throws for an unknown id. */
export function makeRobot(id) {
  const info = modelInfo(id);
  if (!info) throw new Error(`no model "${id}"`);
  return info.json ? Robot.fromJson(info.json) : Robot.model(info.module);
}
