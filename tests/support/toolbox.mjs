// The Python that runs the scripts programToScript and modelToScript write:
// one that can `import roboticstoolbox` (PUMA_PYTHON names one, and must work:
// a PUMA_PYTHON that cannot import the toolbox fails the test; else `python3`
// is used when it can), and any Python 3 for parsing the scripts.

import { spawnSync } from 'node:child_process';

/** `{ python }` that can import roboticstoolbox, or `{ reason }` why there is none. */
export function findToolbox() {
  const given = process.env.PUMA_PYTHON;
  const python = given || 'python3';
  const r = spawnSync(python, ['-c', 'import roboticstoolbox; print(roboticstoolbox.__version__)'],
    { encoding: 'utf8', timeout: 120_000 });
  if (r.status === 0) return { python, version: r.stdout.trim() };
  const why = r.error ? r.error.message : (r.stderr.trim().split('\n').pop() || `exit status ${r.status}`);
  if (given) throw new Error(`PUMA_PYTHON=${given} cannot import roboticstoolbox: ${why}`);
  return { reason: `python3 cannot import roboticstoolbox (${why}); set PUMA_PYTHON to an interpreter that can` };
}

/** Any Python 3 (for parsing the scripts), or null. */
export function findPython() {
  for (const python of [process.env.PUMA_PYTHON, 'python3'].filter(Boolean)) {
    const r = spawnSync(python, ['-c', 'import ast'], { encoding: 'utf8', timeout: 60_000 });
    if (r.status === 0) return python;
  }
  return null;
}

