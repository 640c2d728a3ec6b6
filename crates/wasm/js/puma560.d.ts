/* The PUMA560 pendant's JS API (see puma560.js): the generated bindings with
 * Robot's and Viewer's methods guarded; the types are the bindings' own. */
export * from './puma560_bindings.js';
export { default } from './puma560_bindings.js';
