// Series colours shared by the joint panel's legend dots and the plots.
// Chosen to stay distinguishable for common colour-vision deficiencies
// (Okabe–Ito order), on a white background.

export const JOINT_COLORS = ['#0072b2', '#e69f00', '#009e73', '#cc79a7', '#d55e00', '#56b4e9'];
export const XYZ_COLORS = ['#d62728', '#2ca02c', '#1f77b4'];

// The English names; the page shows t('joints.names') from the catalogue.
export const JOINT_NAMES = ['waist', 'shoulder', 'elbow', 'wrist roll', 'wrist bend', 'wrist twist'];
