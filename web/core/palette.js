// Series colours shared by the joint panel's legend dots and the plots.
// Chosen to stay distinguishable for common colour-vision deficiencies
// (Okabe–Ito order), on a white background.

// Joints 7–12 (a redundant arm, a snake) repeat the six darker (`#000000` Okabe–Ito black and
// the yellow are left out: too close to the axes and unreadable on white).
export const JOINT_COLORS = ['#0072b2', '#e69f00', '#009e73', '#cc79a7', '#d55e00', '#56b4e9',
  '#003f63', '#8a5f00', '#005c43', '#7d4a66', '#803800', '#2f6f8f'];
export const XYZ_COLORS = ['#d62728', '#2ca02c', '#1f77b4'];

// The English names; the page shows t('joints.names') from the catalogue.
export const JOINT_NAMES = ['waist', 'shoulder', 'elbow', 'wrist roll', 'wrist bend', 'wrist twist'];
