// The ghost arms on the view, shared by whoever shows some: the exercise's
// goal arm, a hovered taught point, the IK panel's eight solutions. Each
// owner sets its own list; the view draws them together (goal first, at
// most MAX_GHOSTS), and a click or hover on one goes back to its owner.

/** The view draws at most this many ghost arms (the Viewer's limit). */
export const MAX_GHOSTS = 9;
/** Who comes first when there are more than MAX_GHOSTS. */
const ORDER = ['goal', 'point', 'ik'];

/**
 * @param {object} view the page's view (setGhostArms, onGhostPick, onGhostHover)
 */
export function createGhosts(view) {
  const owners = new Map(); // owner -> {list, onPick, onHover}
  let shown = []; // [{owner, index}] of the drawn list, in order

  function draw() {
    const list = [];
    shown = [];
    for (const owner of ORDER) {
      const o = owners.get(owner);
      if (!o) continue;
      o.list.forEach((g, index) => {
        if (list.length >= MAX_GHOSTS) return;
        list.push(g);
        shown.push({ owner, index });
      });
    }
    if (list.length === 0) view.clearGhostArms();
    else view.setGhostArms(list);
  }

  const route = (kind) => (i) => {
    const hit = shown[i];
    for (const [owner, o] of owners) {
      const index = hit && hit.owner === owner ? hit.index : -1;
      if (kind === 'pick' && index >= 0) o.onPick?.(index);
      if (kind === 'hover') o.onHover?.(index);
    }
  };
  view.onGhostPick(route('pick'));
  view.onGhostHover(route('hover'));

  return {
    /**
     * Shows `owner`'s ghost arms ([{q, style, highlight?}], rad); `onPick(i)`
     * and `onHover(i | -1)` hear about its own arms. An empty list removes them.
     */
    set(owner, list, { onPick, onHover } = {}) {
      if (!ORDER.includes(owner)) throw new Error(`unknown ghost owner ${owner}`);
      if (list.length === 0) owners.delete(owner);
      else owners.set(owner, { list, onPick, onHover });
      draw();
    },
    clear(owner) {
      if (owners.delete(owner)) draw();
    },
  };
}
