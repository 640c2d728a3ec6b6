// How bad a problem the module reports is: the one rule the program check,
// the run and the approach share.

/** Problem kinds that warn (amber) but let the program run; every other kind is an error (red). */
export const WARNING_KINDS = new Set(['TooFast']);

export const severity = (problem) => (WARNING_KINDS.has(problem.kind) ? 'warn' : 'bad');

/** The problems in the order a move shows them: errors first, each group by time. */
export function ordered(problems) {
  return [...problems.filter((p) => severity(p) === 'bad'), ...problems.filter((p) => severity(p) === 'warn')];
}
