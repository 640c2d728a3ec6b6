// Entry point: loads the wasm module, then the page. Kept tiny and free of
// static imports so that a missing or broken module is reported in the
// page instead of leaving it blank.

const status = document.getElementById('status');

// The page's language as soon as the catalogue has arrived (the status line
// says "Loading…" in it); until then, and if it cannot load, English.
let say = (key, english) => english;
const words = import('./i18n/dom.js')
  .then(async (dom) => {
    dom.startLanguage();
    const { t } = await import('./i18n/index.js');
    say = (key) => t(key);
  })
  .catch(() => {});

function fatal(what, err) {
  const detail = err && err.message ? err.message : String(err);
  status.textContent = `${what}: ${detail}`;
  status.classList.add('status-error');
  status.setAttribute('role', 'alert');
  document.getElementById('app')?.setAttribute('hidden', '');
}

async function boot() {
  let pkg;
  try {
    pkg = await import('./pkg/puma560.js');
  } catch (err) {
    await words;
    fatal(say('page.loadFailedJs', 'Could not load the kinematics module (pkg/puma560.js)'), err);
    return;
  }
  const appModule = import('./app.js'); // in parallel with the wasm download
  try {
    await pkg.default();
  } catch (err) {
    await words;
    fatal(say('page.loadFailedWasm', 'Could not load the kinematics module (puma560_bg.wasm)'), err);
    return;
  }
  let app;
  try {
    app = await appModule;
  } catch (err) {
    await words;
    fatal(say('page.loadFailedScripts', 'Could not load the page scripts'), err);
    return;
  }
  try {
    app.start(pkg, status);
  } catch (err) {
    await words;
    fatal(say('page.startFailed', 'The teach pendant failed to start'), err);
    console.error(err); // the stack, for whoever debugs it; the page already says what failed
  }
}

boot();
