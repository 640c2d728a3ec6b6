// The PUMA560 pendant's JS API: the wasm-bindgen module (puma560_bindings.js)
// with its two classes guarded.
//
// wasm-bindgen's generated methods read the Rust object's pointer from
// `this`; called on the wrong object, after `free()`, or (Viewer.setPose)
// with something that is not a live Robot, they throw a bare Error without
// a `kind`. Here each method of `Robot` and `Viewer` first checks its
// receiver (and Robot arguments) and throws the module's own
// `KinematicsError` (`kind: "WrongThis"` or `"Freed"`) instead. Everything
// else — argument reading, plain-value results, every other error — is the
// Rust adapter's (crates/wasm/src).
//
// `free()` releases a Robot's or Viewer's wasm memory; `Symbol.dispose` does
// the same, so `using robot = Robot.puma560()` frees it at the end of a scope.
// Every other result is a plain value that needs nothing freed.

import init, * as bindings from './puma560_bindings.js';

export * from './puma560_bindings.js';
export default init;

/**
 * Whether `value` is an instance of `Class`; false, not a throw, for a Proxy
 * whose getPrototypeOf throws.
 */
function isInstance(value, Class) {
  try {
    return value instanceof Class;
  } catch {
    return false;
  }
}

/** Throws unless `value` is a live (not freed) instance of `Class`. */
function checkLive(value, Class, className, what) {
  if (!isInstance(value, Class)) {
    throw bindings.__makeError('WrongThis', '{what} must be a {className} (made by {className}.…), not another object',
      ['what', what, 'className', className]);
  }
  if (!value.__wbg_ptr) {
    throw bindings.__makeError('Freed', '{what} is a {className} that has been freed (free() was called on it)',
      ['what', what, 'className', className]);
  }
}

/**
 * Wraps every method and getter of `Class.prototype` so it checks `this`
 * first, and the arguments listed in `robotArgs[method]` are live Robots.
 */
function guard(Class, className, robotArgs = {}) {
  const proto = Class.prototype;
  for (const key of Object.getOwnPropertyNames(proto)) {
    if (key === 'constructor') continue;
    const d = Object.getOwnPropertyDescriptor(proto, key);
    const receiver = `the receiver of ${className}.${key}`;
    if (typeof d.value === 'function') {
      const method = d.value;
      const robots = robotArgs[key] ?? [];
      d.value = {
        [key](...args) {
          checkLive(this, Class, className, receiver);
          for (const i of robots) checkLive(args[i], bindings.Robot, 'Robot', `argument ${i + 1} of ${className}.${key}`);
          return method.apply(this, args);
        },
      }[key];
    } else if (d.get) {
      const get = d.get;
      const named = { get [key]() { checkLive(this, Class, className, receiver); return get.call(this); } };
      d.get = Object.getOwnPropertyDescriptor(named, key).get;
    } else {
      continue;
    }
    Object.defineProperty(proto, key, d);
  }
  // Disposal is idempotent (free() then the end of a `using` scope); free()
  // itself refuses a second call.
  if (Symbol.dispose) {
    proto[Symbol.dispose] = function dispose() {
      if (isInstance(this, Class) && this.__wbg_ptr) proto.free.call(this);
    };
  }
}

guard(bindings.Robot, 'Robot');
guard(bindings.Viewer, 'Viewer', { setPose: [0], setGhostArms: [0] });

// programToScript (a taught program as a Robotics Toolbox script) is its own
// module, pkg/script.js: ~10 KB gzip that a page loads only when it exports
// a script.
