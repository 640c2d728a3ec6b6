// The course page's script: embeds the pendants whose page `?pendant=`
// names and records every message they send, for the test to read.
// embed.js comes from the pendant's own server, another origin (as a
// school's page would import it): that needs the server's CORS header.

const params = new URLSearchParams(location.search);
const src = params.get('pendant');
const lang = params.get('lang') ?? undefined;
const panels = params.get('panels') ?? undefined;

window.course = { pendants: [], events: [[], []] };
window.course.ready = import(new URL('embed.js', src).href).then(({ embedPendant }) => Promise.all(['arm-a', 'arm-b'].map(async (id, i) => {
  const p = await embedPendant(document.getElementById(id), { src, q: i === 0 ? [0, 0, 0, 0, 0, 0] : [90, 0, -90, 0, 0, 0], unit: 'deg', lang, panels });
  for (const type of ['pose', 'goal', 'error', 'ready']) p.on(type, (msg) => window.course.events[i].push(msg));
  window.course.pendants[i] = p;
  return p.info;
})));
