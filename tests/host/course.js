// The course page's script: embeds the pendants whose page `?pendant=`
// names and records every message they send, for the test to read.
import { embedPendant } from './embed.js';

const params = new URLSearchParams(location.search);
const src = params.get('pendant');
const lang = params.get('lang') ?? undefined;

window.course = { pendants: [], events: [[], []] };
window.course.ready = Promise.all(['arm-a', 'arm-b'].map(async (id, i) => {
  const p = await embedPendant(document.getElementById(id), { src, q: i === 0 ? [0, 0, 0, 0, 0, 0] : [90, 0, -90, 0, 0, 0], unit: 'deg', lang });
  for (const type of ['pose', 'goal', 'error', 'ready']) p.on(type, (msg) => window.course.events[i].push(msg));
  window.course.pendants[i] = p;
  return p.info;
}));
