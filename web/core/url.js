// Reads the page's query string. Never throws; a malformed value is
// reported in `problems` (shown as notices, in the page's language) and
// ignored, the rest of the link still applies. Every number is in the
// page's units: angles in `unit` (deg unless unit=rad), lengths in
// `length` (m unless length=mm).
//
//   q=0,-45,-30,0,45,0        the pose (one value per joint: an angle, or a length for a
//                             prismatic joint)
//   unit=deg|rad  length=m|mm lang=zh|en
//   model=used|printed|ur5|…  the arm (the paper's two tables or a bundled model)
//   embed=1  panels=…  origin=https://host.example (the host page allowed to drive it)
//   goal=x,y,z,roll,pitch,yaw an exercise's goal pose (RPY zyx, as the readout)
//   goalq=…                   or its goal joints (one value per joint; the goal arm is drawn)
//   tol=pos,ang               how near counts as reached (default 5 mm, 2°)
//   lock=4,5,6                joints the student cannot move (1-based)
//   prog=…                    the taught program, compressed (see programLink.js)
//   dh=…                      an edited DH table (a model's JSON), compressed the same way;
//                             it wins over model=, and q= is read against its joints

import { parseNumberList, DEG_PER_RAD, LENGTH } from './format.js';
import { CATALOGUES, t } from '../i18n/index.js';
import { parsePanels } from './layout.js';

/** The language `?lang=` names ("zh", "en"; "zh-CN", "EN" too), or null when absent or unknown. */
export function queryLanguage(search) {
  const raw = new URLSearchParams(search).get('lang');
  if (raw === null) return null;
  const code = raw.trim().toLowerCase().split(/[-_]/)[0];
  return Object.hasOwn(CATALOGUES, code) ? code : null;
}

const TRUE = new Set(['', '1', 'true', 'yes', 'on']);
const FALSE = new Set(['0', 'false', 'no', 'off']);

/** The models parseQuery knows without the module: the paper's two tables, six revolute joints. */
export const PAPER_MODELS = Object.freeze(['used', 'printed'].map((id) => Object.freeze({ id, kinds: Object.freeze(Array(6).fill('revolute')) })));

/**
 * @param {string} search location.search
 * @param {{models?: {id: string, kinds: string[]}[]}} [options] the arms `model=` may name
 *   (the page's models.js; the paper's two by default) and their joints' kinds, which say how
 *   many values `q=` and `goalq=` hold and which are lengths
 * @returns {{q: Float64Array|null, unit: 'deg'|'rad', length: 'm'|'mm', embed: boolean,
 *   panels: string[]|null, lang: string|null, model: string|null, goal: object|null,
 *   tol: {pos, ang}|null, lock: number[], origin: string|null, prog: string|null,
 *   problems: string[]}} `panels` null: the defaults for `embed`
 */
export function parseQuery(search, { models = PAPER_MODELS } = {}) {
  const params = new URLSearchParams(search);
  const problems = [];

  let unit = 'deg';
  const rawUnit = params.get('unit');
  if (rawUnit !== null) {
    const u = rawUnit.trim().toLowerCase();
    if (u === 'rad' || u === 'radian' || u === 'radians') unit = 'rad';
    else if (u === 'deg' || u === 'degree' || u === 'degrees' || u === '') unit = 'deg';
    else problems.push(t('url.badUnit', { given: clip(rawUnit) }));
  }


  let embed = false;
  const rawEmbed = params.get('embed');
  if (rawEmbed !== null) {
    const e = rawEmbed.trim().toLowerCase();
    if (TRUE.has(e)) embed = true;
    else if (!FALSE.has(e)) problems.push(t('url.badEmbed', { given: clip(rawEmbed) }));
  }

  const { panels, problems: panelProblems } = parsePanels(params.get('panels'));
  for (const p of panelProblems) problems.push(t(p.key, p.params));

  const rawLang = params.get('lang');
  const lang = queryLanguage(search);
  if (rawLang !== null && lang === null) {
    problems.push(t('url.badLang', { given: clip(rawLang), known: Object.keys(CATALOGUES).map((c) => `lang=${c}`) }));
  }

  let length = 'm';
  const rawLength = params.get('length');
  if (rawLength !== null) {
    const l = rawLength.trim().toLowerCase();
    if (Object.hasOwn(LENGTH, l)) length = l;
    else problems.push(t('url.badLength', { given: clip(rawLength) }));
  }
  const toRad = (v) => (unit === 'rad' ? v : v / DEG_PER_RAD);
  const toM = LENGTH[length].toM;

  let model = null;
  const rawModel = params.get('model');
  if (rawModel !== null) {
    const m = rawModel.trim().toLowerCase();
    if (models.some((x) => x.id === m)) model = m;
    else problems.push(t('url.badModel', { given: clip(rawModel), known: models.map((x) => `model=${x.id}`) }));
  }
  // The arm's joints: how many values q= and goalq= hold, and which are lengths. With dh= the
  // arm is known only once the table is unpacked: q= is read then (jointValues), not here.
  const dh = params.get('dh');
  const kinds = (models.find((x) => x.id === (model ?? 'used')) ?? PAPER_MODELS[0]).kinds;
  const dof = dh === null ? kinds.length : 12;
  const toJoint = (v, i) => (kinds[i] === 'prismatic' ? toM(v) : toRad(v));

  let q = null;
  const rawQ = params.get('q');
  if (rawQ !== null && dh === null) {
    const read = jointValues(rawQ, kinds, { unit, length });
    if (read.problem) problems.push(read.problem);
    else q = read.q;
  }

  // The exercise: a goal pose or goal joints, its tolerance, locked joints.
  let goal = null;
  const rawGoal = params.get('goal');
  const rawGoalQ = params.get('goalq');
  if (rawGoal !== null && rawGoalQ !== null) {
    problems.push(t('url.twoGoals'));
  } else if (rawGoal !== null) {
    const v = someNumbers(rawGoal, 'goal', 6, problems);
    if (v) goal = { xyz: v.slice(0, 3).map(toM), rpy: v.slice(3).map(toRad) };
  } else if (rawGoalQ !== null) {
    const v = someNumbers(rawGoalQ, 'goalq', dof, problems);
    if (v) goal = { q: v.map(toJoint) };
  }

  let tol = null;
  const rawTol = params.get('tol');
  if (rawTol !== null) {
    const { values, bad } = parseNumberList(rawTol);
    if (bad !== null || values.length !== 2 || !values.every((v) => Number.isFinite(v) && v > 0)) {
      problems.push(t('url.badTol', { given: clip(rawTol) }));
    } else {
      tol = { pos: toM(values[0]), ang: toRad(values[1]) };
    }
  }

  let lock = [];
  const rawLock = params.get('lock');
  if (rawLock !== null && rawLock.trim() !== '') {
    const { values, bad } = parseNumberList(rawLock);
    if (bad !== null || !values.every((v) => Number.isInteger(v) && v >= 1 && v <= dof)) {
      problems.push(t('url.badLock', { given: clip(rawLock), dof }));
    } else {
      lock = [...new Set(values.map((v) => v - 1))].sort((a, b) => a - b);
    }
  }

  // The host page allowed to drive an embed: an origin, nothing more.
  let origin = null;
  const rawOrigin = params.get('origin');
  if (rawOrigin !== null) {
    origin = parseOrigin(rawOrigin);
    if (origin === null) problems.push(t('url.badOrigin', { given: clip(rawOrigin) }));
  }

  const prog = params.get('prog');

  return { q, rawQ, unit, length, embed, panels, lang, model, goal, tol, lock, origin, prog, dh, problems };
}

/**
 * The joint vector `raw` (a `q=` value) of an arm whose joints are `kinds`, in the link's units
 * (`unit` for angles, `length` for a prismatic joint's value): `{q}` (rad, m), or `{problem}`
 * in words.
 */
export function jointValues(raw, kinds, { unit = 'deg', length = 'm' } = {}) {
  const { values, bad } = parseNumberList(raw);
  if (bad !== null) return { problem: t('url.qNotNumber', { given: clip(raw), bad: clip(bad), unit: t(`unit.${unit}`) }) };
  if (values.length !== kinds.length) return { problem: t('url.qCount', { given: clip(raw), count: values.length, dof: kinds.length }) };
  const toM = LENGTH[length].toM;
  return { q: Float64Array.from(values, (v, i) => (kinds[i] === 'prismatic' ? toM(v) : unit === 'rad' ? v : v / DEG_PER_RAD)) };
}

/** `count` numbers from `raw`, or null with a problem for parameter `name`. */
function someNumbers(raw, name, count, problems) {
  const { values, bad } = parseNumberList(raw);
  if (bad !== null || values.length !== count || !values.every(Number.isFinite)) {
    problems.push(t('url.badSix', { name, given: clip(raw), count }));
    return null;
  }
  return values;
}

/**
 * `raw` as a serialised origin ("https://host.example:8443") when it is
 * exactly one — an http(s) scheme, a host, an optional port, no path,
 * query or credentials — else null.
 */
export function parseOrigin(raw) {
  let u;
  try {
    u = new URL(String(raw).trim());
  } catch {
    return null;
  }
  if (u.protocol !== 'https:' && u.protocol !== 'http:') return null;
  if (u.username || u.password || u.search || u.hash || (u.pathname !== '/' && u.pathname !== '')) return null;
  return u.origin;
}

/** At most 40 characters of user text, for a message. */
function clip(text) {
  const s = String(text);
  return s.length > 40 ? `${s.slice(0, 39)}…` : s;
}
