// hallux-view's namespace and small helpers shared by the other scripts.
'use strict';
var hallux = {};

// Errors anywhere on the page are collected (the browser test reads them)
// and shown over the scene, so a broken page never looks like a still one.
hallux.errors = [];
hallux.fail = function (message) {
  hallux.errors.push(String(message));
  const box = document.getElementById('message');
  if (box) {
    box.hidden = false;
    box.textContent = hallux.errors.join('\n');
  }
};
window.addEventListener('error', function (e) { hallux.fail(e.message || String(e)); });
window.addEventListener('unhandledrejection', function (e) { hallux.fail(String(e.reason)); });

hallux.clamp = function (x, lo, hi) { return Math.min(hi, Math.max(lo, x)); };

// Index of the last element of the ascending array `a` that is <= x + eps;
// 0 when x is before the first.
hallux.lastAtOrBefore = function (a, x) {
  const eps = 1e-9;
  let lo = 0, hi = a.length - 1;
  if (hi < 0 || x + eps < a[0]) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (a[mid] <= x + eps) lo = mid; else hi = mid - 1;
  }
  return lo;
};

hallux.el = function (tag, attrs, children) {
  const e = document.createElement(tag);
  for (const k in attrs || {}) {
    if (k === 'text') e.textContent = attrs[k];
    else if (k === 'style') e.style.cssText = attrs[k];
    else e.setAttribute(k, attrs[k]);
  }
  for (const c of children || []) e.appendChild(c);
  return e;
};
