// 简体中文. The same keys as en.js (`errors` for every error kind, `text`
// for every page string), worded with the paper's terms: 关节 joint, 位姿
// pose, 正运动学 forward kinematics, 逆运动学 inverse kinematics, 轨迹
// trajectory, 示教 teach, 示教点 taught point, 程序 program, 奇异 singular,
// 关节限位 joint limits, 工具坐标系 tool frame, 世界坐标系 world frame, 点动 jog.
// Error functions get the Error's fields (SI units) and the unit
// preferences, as in en.js; field values that are names or paths from the
// module (`what`, `field`, `path`, JSON details) are shown as they are.

import { angle, length, int, str, numbers, secondsUp, nearLimit, arm } from './words.js';

const { nonFinite, num } = numbers({ infinite: '无穷大', minusInfinite: '负无穷大', notANumber: '非数值' });

/** "3 个" style counts need no plural; lists use the ideographic comma. */
const list = (items) => items.join('、');

const PROBLEMS = {
  // InvalidModel
  WrongLinkCount: (e) => `机器人应有 1 到 ${num(e.limit)} 个连杆，此模型有 ${num(e.value)} 个`,
  NotSixRevolute: (e) => `${str(e.field)}：此类机械臂必须正好有 ${num(e.limit)} 个不反向的转动关节（此模型有 ${num(e.value)} 个连杆）`,
  WrongPoseLength: (e) => `命名位姿 ${str(e.field)} 有 ${num(e.value)} 个值；每个关节一个，应为 ${num(e.limit)} 个`,
  NotFinite: (e) => (e.field ? `${str(e.field)} 为${nonFinite(e.value)}；它必须是有限数`
    : `第 ${int(e.index)} 个元素为${nonFinite(e.value)}；每个元素都必须是有限数`),
  TooLarge: (e) => `${str(e.field)} 为 ${num(e.value)}，但其绝对值最多为 ${num(e.limit)}`,
  ReversedLimits: (e, p) => `关节限位 ${str(e.field)} 的最小值必须小于最大值，但实际为 ${angle(e.value, p)} … ${angle(e.limit, p)}`,
  LimitSpanTooLarge: (e, p) => `关节限位 ${str(e.field)} 的范围为 ${angle(e.value, p)}，超过三整圈（${angle(e.limit, p)}）`,
  BadLastRow: (e) => `变换矩阵的最后一行必须是 0, 0, 0, 1（${e.field ?? `第 ${int(e.index)} 个元素`} 为 ${num(e.value)}）`,
  NotOrthonormal: () => '其旋转部分不是正交矩阵',
  Reflection: () => '其旋转部分是镜像（行列式为 −1）',
  // InvalidTime
  TooFewSamples: (e) => `轨迹至少需要 ${num(e.limit)} 个采样点，而不是 ${num(e.value)} 个`,
  TooManySamples: (e) => `${num(e.value)} 个采样点太多；最多 ${num(e.limit)} 个`,
  StepTooSmall: (e) => `${num(e.value)} s 的步长会产生过多采样点；请至少使用 ${num(e.limit)} s`,
  Negative: (e) => `第 ${int(e.index)} 个采样点的时刻为 ${num(e.value)} s；时间不能为负`,
  NotIncreasing: (e) => `第 ${int(e.index)} 个采样点（${num(e.value)} s）不在前一个采样点（${num(e.limit)} s）之后`,
  SamplesTooClose: (e) => `第 ${int(e.index)} 个采样点距前一个仅 ${num(e.value)} s；至少应为 ${num(e.limit)} s`,
  TooShort: (e) => `运动持续 ${num(e.value)} s；至少应持续 ${num(e.limit)} s`,
  TooLong: (e) => `运动持续 ${num(e.value)} s；最多可持续 ${num(e.limit)} s`,
  BadStep: (e) => `步长至少应为 ${num(e.limit)} s，而不是 ${num(e.value)}`,
  BadDuration: (e) => `时长必须是有限的秒数，且不小于步长（${num(e.limit)} s），而不是 ${num(e.value)}`,
  BadSampleCount: (e) => `采样点数必须是整数，而不是 ${num(e.value)}`,
  // NotATransform
  TooFar: (e, p) => `其平移量（第 ${int(e.index)} 个元素）为 ${length(e.value, p)}，超过 ${length(e.limit, p)}`,
  // UnsupportedGeometry
  WrongTwist: (e, p) => `扭角 ${str(e.parameter)} 为 ${angle(e.value, p)}，但必须为 ${angle(e.required, p)}（或与之相差 180°）`,
  AxesDoNotIntersect: (e, p) => `连杆长度 ${str(e.parameter)} 为 ${length(e.value, p)}，但必须为 0，各轴才能相交`,
  WristOffset: (e, p) => `腕部偏置 ${str(e.parameter)} 为 ${length(e.value, p)}，但必须为 0，腕部各轴才能交于一点`,
  ZeroUpperArm: (e, p) => `上臂 ${str(e.parameter)} 为 ${length(e.value, p)}，太短`,
  ZeroForearm: (e, p) => `从 ${str(e.parameter)} 起的前臂为 ${length(e.value, p)}，太短`,
};
const problem = (e, p) => {
  if (Object.hasOwn(PROBLEMS, e.problem)) return PROBLEMS[e.problem](e, p);
  throw new Error(`no text for problem ${e.problem}`);
};

/** 模块的类型名（"array of 6 numbers"、"array of 1 to 12 numbers"）的中文。 */
const typeName = (detail) => {
  const count = /^array of ([0-9]+)(?: to ([0-9]+))? numbers$/.exec(String(detail));
  if (!count) return TYPES[detail] ?? str(detail);
  return count[2] ? `由 ${count[1]} 到 ${count[2]} 个数值组成的列表` : `由 ${count[1]} 个数值组成的列表`;
};
const TYPES = {
  object: '对象', array: '列表', string: '文本', number: '数值',
};

const PROGRAM = {
  NotJson: (e) => `它不是 JSON（${str(e.detail)}）`,
  WrongType: (e) => `${str(e.path) || '程序'} 必须是${typeName(e.detail)}`,
  Missing: (e) => `缺少 ${str(e.path)}`,
  UnknownField: (e) => `${str(e.path) || '程序'} 含有程序中不存在的字段“${str(e.detail)}”`,
  BadFormat: (e) => `其格式为“${str(e.detail)}”，而不是“puma-pendant-program”`,
  BadVersion: (e) => `它是第 ${num(e.value)} 版；本示教器读取第 ${num(e.limit)} 版`,
  BadName: (e) => `示教点名称“${str(e.detail)}”必须有 1 到 ${num(e.limit)} 个字符`,
  DuplicateName: (e) => `有两个示教点都叫“${str(e.detail)}”`,
  UnknownPoint: (e) => `${str(e.path)} 指向“${str(e.detail)}”，但它不是程序中的示教点`,
  UnknownMoveType: (e) => `${str(e.path)} 为“${str(e.detail)}”；运动指令只能是 MoveJ、MoveL 或 Wait`,
  BadDuration: (e) => `${str(e.path)} 为 ${num(e.value)} s；时长必须为正且最多 ${num(e.limit)} s`,
  TooMany: (e) => `${str(e.path)} 有 ${num(e.value)} 项，超过允许的 ${num(e.limit)} 项`,
  NoMoves: () => '它没有任何运动指令',
  NotUnicode: (e) => `${str(e.path)} 不是有效的 Unicode 文本（含有不成对的 UTF-16 代理项）`,
  BadJoints: (e, p) => `${str(e.path)} 为 ${Number.isFinite(e.value) ? angle(e.value, p) : nonFinite(e.value)}；关节角必须是有限数且在 ±${angle(e.limit, p)} 以内`,
};

const BODIES = {
  floor: '地面',
  pedestal: '底座',
  link1: '腰部（连杆 1）',
  link2: '上臂（连杆 2）',
  link3: '前臂（连杆 3）',
  link4: '腕部转动部分（连杆 4）',
  link5: '腕部弯曲部分（连杆 5）',
  link6: '末端法兰（连杆 6）',
};

/** A body of selfCollisions and Collision ("link3", "pedestal", …) in words. */
const body = (name) => {
  // Another arm's links are numbered (the PUMA560's names would be wrong for them), as are links past six.
  const m = /^link(\d{1,2})$/.exec(name);
  if (Object.hasOwn(BODIES, name) && (arm.paper || !m)) return BODIES[name];
  if (!m) throw new Error(`no words for ${name}`);
  return `连杆 ${m[1]}`;
};

const SINGULARITY = {
  Wrist: '腕部奇异位形（关节 4 与关节 6 共轴）',
  Elbow: '肘部奇异位形（手臂伸直或折叠）',
  Shoulder: '肩部奇异位形（腕心位于腰部轴线上方）',
};

const REACH = {
  TooFar: '离肩部比手臂伸直时所能到达的更远',
  TooClose: '离肩部比手臂折叠时所允许的更近',
  InsideShoulderOffset: '位于肩部偏置绕腰部轴线扫出的圆内',
};

/** Singular's and ConfigChange's jumps: "J4 将突然转动 180.0°，J6 将突然转动 −180.0°". */
const jumps = (list, p) => list.map((j) => `J${int(j.joint)} 将突然转动 ${angle(j.by, p)}`).join('，');

const errors = {
  // the page's own errors (goal.js, host.js, programLink.js)
  BadGoal: (e) => (e.problem === 'BadTolerance'
    ? '容差需要一个位置值和一个角度值，且都为正数'
    : '目标需要一个位姿（T，或 x、y、z 与横滚、俯仰、偏航角）或六个关节角'),
  BadMessage: (e) => ({
    MissingField: `消息缺少字段 ${e.field}`,
    BadValue: `消息中的 ${e.field} 无效`,
    UnknownType: '未知的消息类型',
    BadVersion: '不支持的协议版本',
    TooLarge: '消息过大',
  }[e.problem] ?? (() => { throw new Error('no words'); })()),
  NotRunnable: (e) => (e.problem === 'NoProgram' ? '没有可运行的程序' : `程序无法运行：${e.message}`),
  BadLink: () => '链接中的程序已损坏（可能在复制时被截断）',
  WrongLength: (e) => (e.expected !== undefined
    ? `${e.what} 需要 ${int(e.expected)} 个值，但有 ${e.length} 个`
    : `${e.what} 需要 ${int(e.multiple)} 的整数倍个值，最多 ${int(e.max)} 个，但有 ${e.length} 个`),
  NotFinite: (e) => `${e.what}：第 ${e.index} 个值为${nonFinite(e.value)}；每个值都必须是有限数`,
  OutOfLimits: (e, p) => (typeof e.current === 'number'
    ? `J${e.joint} 将到达 ${angle(e.value, p, 2, 4)}，超出其限位 ${angle(nearLimit(e), p)}；它现在为 ${angle(e.current, p, 2, 4)}`
    : `J${e.joint} 为 ${angle(e.value, p, 2, 4)}，超出其关节限位 ${angle(e.min, p)} … ${angle(e.max, p)}`),
  Unreachable: (e, p) => {
    if (!Object.hasOwn(REACH, e.reason)) throw new Error(`no text for ${e.reason}`);
    return `目标不可达：腕心${REACH[e.reason]}，在工作空间之外 ${length(e.by, p)}`;
  },
  NoSuchConfiguration: (e) => `此目标没有构型为“${e.config}”的逆运动学解`,
  BadConfiguration: (e) =>
    `无法识别构型“${e.given}”：请用 l/r（左肩/右肩）、u/d（肘上/肘下）和 n/f（腕部不翻转/翻转），例如“lun”`,
  UnknownPose: (e) => `没有名为“${e.pose}”的位姿；已有的位姿为 ${list(e.known)}`,
  UnknownModel: (e) => `没有名为“${e.model}”的内置机械臂；内置的机械臂为 ${list(e.known)}`,
  BadJointIndex: (e) => `没有关节 ${e.index}：关节编号为 1 到 ${int(e.dof)}`,
  NotSolved: (e) => `限位内没有能到达该目标的关节值：数值逆运动学已尝试 ${int(e.seeds)} 个初值`,
  Json: (e) => `无法读取机器人模型的 JSON：${e.detail}`,
  InvalidModel: (e, p) => `机器人模型无效：${problem(e, p)}`,
  InvalidTime: (e, p) => `时间不可用：${problem(e, p)}`,
  NotATransform: (e, p) => `该矩阵不是刚体变换：${problem(e, p)}`,
  UnsupportedGeometry: (e, p) => `封闭形式的逆运动学需要 PUMA 型机械臂：${problem(e, p)}`,
  OutOfRange: (e) => `${e.what}：第 ${e.index} 个值为 ${num(e.value)}，超过允许的 ${num(e.limit)}`,
  BadRpyOrder: (e) => `无法识别 RPY 顺序“${e.given}”：请用“zyx”或“xyz”`,
  BadLanguage: (e) => `没有脚本语言“${e.given}”；已有的语言为 ${list(e.known)}`,
  WrongType: (e) => `${e.what} 必须是 ${e.expected}，而不是 ${e.got}`,
  Unreadable: (e) => `无法读取 ${e.what}`,
  TooLong: (e) => `${e.what} 超过 ${e.max} 个字符`,
  NotUnicode: (e) => `${e.what} 不是有效的 Unicode 文本（含有不成对的 UTF-16 代理项）`,
  UnknownPart: (e) => `三维视图中没有名为“${e.part}”的部件`,
  Canvas: () => '此浏览器未能为三维视图提供二维绘图上下文',
  WrongThis: (e) => `${e.what} 必须是 ${e.className}`,
  Freed: (e) => `${e.what} 已被释放，不能再使用`,
  BadJogFrame: (e) => `无法识别点动坐标系“${e.given}”：请用“world”（世界坐标系）或“tool”（工具坐标系）`,
  Singular: (e, p) => {
    if (!Object.hasOwn(SINGULARITY, e.singularity)) throw new Error(`no text for ${e.singularity}`);
    return e.jumps.length > 0
      ? `途经${SINGULARITY[e.singularity]}：若保持构型，${jumps(e.jumps, p)}`
      : `运动经过${SINGULARITY[e.singularity]}，此处构型不确定`;
  },
  ConfigChange: (e, p) => `此运动需要构型“${e.to}”，但手臂处于“${e.from}”；直线运动不能改变构型`
    + (e.jumps.length > 0 ? `，若保持构型，${jumps(e.jumps, p)}` : ''),
  TooFast: (e, p) => `J${int(e.joint)}：峰值速度 ${angle(Math.abs(e.value), p)}/s 超过限值 ${angle(e.limit, p)}/s；`
    + (Number.isFinite(e.minDuration) ? `此运动至少需要 ${secondsUp(e.minDuration)} s` : '在此限值下该关节不能运动'),
  Collision: (e, p) => `自碰撞：${body(e.b)}将与${body(e.a)}相碰，重叠 ${length(Math.max(0, -e.distance), p)}`,
  InvalidProgram: (e, p) => {
    if (!Object.hasOwn(PROGRAM, e.problem)) throw new Error(`no text for ${e.problem}`);
    return `程序无效：${PROGRAM[e.problem](e, p)}`;
  },
};

/** The module's model names, as the page shows them. */
const MODEL_NAMES = {
  'PUMA560 (paper Table 1)': 'PUMA560（论文表 1）',
  'PUMA560 (Table 1 as printed)': 'PUMA560（按原文印刷的表 1）',
};

const SING_NAMES = { wrist: '腕部', elbow: '肘部', shoulder: '肩部' };

const text = {
  // exercises (exercise.js, goal.js) and links (link.js, url.js)
  'exercise.title': '练习',
  'exercise.none': '未设目标。先在学生要到达的位姿设为目标，再把机械臂移到起点，然后分享练习。',
  'exercise.setPose': '以此位姿为目标',
  'exercise.setPoseTitle': '以当前末端位姿为目标（画出目标坐标系）',
  'exercise.setJoints': '以此关节角为目标',
  'exercise.setJointsTitle': '以当前关节角为目标（同时画出目标机械臂）',
  'exercise.clear': '清除目标',
  'exercise.tolerance': '到达容差',
  'exercise.tolPosLabel': '位置容差',
  'exercise.tolAngLabel': '姿态容差',
  'exercise.badTol': '容差需要两个正数；保留原来的容差。',
  'exercise.lock': '锁定关节',
  'exercise.lockTitle': ({ joint }) => `锁定 J${joint}：学生无法转动它`,
  'exercise.lockedReason': ({ joint }) => `本练习锁定了 J${joint}`,
  'exercise.lockedRefused': ({ joint }) => `未应用：本练习锁定了 J${joint}。`,
  'exercise.copyLink': '复制链接',
  'exercise.copyLinkTitle': '复制指向本页当前状态的链接：位姿、单位、练习和程序',
  'exercise.share': '分享为练习',
  'exercise.shareTitle': '复制可嵌入的练习链接：从此位姿出发，到达此目标',
  'exercise.linkLabel': '链接',
  'exercise.copied': '链接已复制。',
  'exercise.sharedCopied': '练习链接已复制：在课程页面中把它作为 640 × 480 的 iframe 的 src。',
  'exercise.copyFailed': '浏览器不允许复制；链接已在框中选中，请按 Ctrl+C。',
  'exercise.reached': ({ pos, ang }) => `已到达目标：相差 ${pos}，${ang}。`,
  'exercise.away': ({ pos, ang, tolPos, tolAng }) => `目标：相差 ${pos}，${ang}；需在 ${tolPos}、${tolAng} 以内。`,
  'exercise.reachedShort': '✓ 已到达目标',
  'exercise.awayShort': ({ pos, ang }) => `距目标 ${pos} · ${ang}`,
  'joints.locked': ({ joint }) => `本练习锁定了 J${joint}`,
  'url.badLength': ({ given }) => `已忽略 length=${given}：请用 length=m 或 length=mm。`,
  'url.dhIgnored': ({ detail }) => `已忽略链接中的 D-H 表（dh=）：${detail}`,
  'url.badModel': ({ given, known }) => `已忽略 model=${given}：请用 ${known.join('、')} 之一。`,
  'url.twoGoals': '已忽略 goal= 和 goalq=：链接只能以一种方式给出目标，位姿或关节角。',
  'url.badSix': ({ name, given, count }) => `已忽略 ${name}=${given}：需要 ${count} 个数。`,
  'url.badTol': ({ given }) => `已忽略 tol=${given}：需要两个正数（位置和角度）；使用 5 mm 和 2°。`,
  'url.badLock': ({ given, dof }) => `已忽略 lock=${given}：需要 1 到 ${dof} 的关节编号。`,
  'url.badOrigin': ({ given }) => `已忽略 origin=${given}：需要形如 https://course.example 的源；宿主页面无法控制本示教器。`,
  'url.goalRefused': ({ detail }) => `已忽略链接中的目标：${detail}`,
  'url.programIgnored': ({ detail }) => `已忽略链接中的程序：${detail}`,
  'error.unknown': '出现了错误',

  // the page
  'page.title': 'PUMA560 示教器',
  'page.description': '在浏览器中驱动仿真的 PUMA560 机械臂：关节滑块、正运动学与逆运动学，以及论文中的 A→B 轨迹，由 Rust/WebAssembly 计算。',
  'page.subtitle': '论文表 1 的改进 DH 模型 · 运动学由 Rust/WebAssembly 计算',
  'page.settings': '显示设置',
  'page.model': '模型',
  'page.angles': '角度',
  'page.lengths': '长度',
  'page.loading': '正在加载运动学模块…',
  'page.loadFailedJs': '无法加载运动学模块（pkg/puma560.js）',
  'page.loadFailedWasm': '无法加载运动学模块（puma560_bg.wasm）',
  'page.loadFailedScripts': '无法加载页面脚本',
  'page.startFailed': '示教器启动失败',
  'list.sep': '，',
  'unit.deg': '度',
  'unit.rad': '弧度',

  // the page's link
  'url.badUnit': ({ given }) => `已忽略 unit=${given}：请用 unit=deg 或 unit=rad；q 按度读取。`,
  'url.qNotNumber': ({ given, bad, unit }) => `已忽略 q=${given}：“${bad}”不是数值。应为六个以逗号分隔的关节角（单位：${unit}）；显示默认位姿。`,
  'url.qCount': ({ given, count, dof }) => `已忽略 q=${given}：应为 ${dof} 个关节变量，实际为 ${count} 个；显示默认位姿。`,
  'url.badEmbed': ({ given }) => `已忽略 embed=${given}：请用 embed=1。`,
  'url.badLang': ({ given, known }) => `已忽略 lang=${given}：请用 ${known.join(' 或 ')}。`,
  // layout.js: ?panels=（名称是网址里的原词）
  'layout.unknownPanels': ({ given, known }) => `已忽略 panels= 中的 ${given.map((g) => `“${g}”`).join('、')}；可用的部分为 ${known}。`,
  'layout.noPanels': ({ given, known }) => `已忽略 panels=${given}：其中没有 ${known} 中的任何一项；显示默认部分。`,

  // 3D view
  'view.label': '三维视图',
  'view.canvasLabel': '机械臂的三维视图。拖动末端、其坐标轴手柄或旋转环可移动末端，拖动连杆可转动其关节；拖动空白处旋转视角，右键拖动或按住 Shift 拖动平移，滚轮或双指捏合缩放；方向键旋转，加号和减号缩放。',
  'view.reset': '重置视图',
  'view.resetTitle': '重置视图（或双击视图）',
  'view.hint': '拖动末端或连杆：移动机械臂 · 空白处：旋转视角 · 右键/Shift 拖动：平移 · 滚轮：缩放',
  'view.hintTouch': '拖动末端或连杆：移动机械臂 · 单指拖动空白处：旋转视角 · 双指拖动：平移 · 双指捏合：缩放',
  'drag.stopped': ({ reason }) => `拖动已停止：${reason}`,
  'drag.jointLimit': ({ joint }) => `J${joint} 已到限位`,
  'view.options': '视图选项',
  'view.jointAxes': '关节轴',
  'view.trail': '末端路径',
  'view.shadow': '阴影',
  'view.toolFrame': '工具坐标系',
  'view.singularities': '奇异位形',
  'view.workspace': '工作空间',
  'workspace.outsideBy': ({ distance }) => `目标在工作空间之外 ${distance}。`,
  'view.labels': '标注',
  // 视图在关节 5、3、1 旁标注的奇异距离（“腕部 3.2°”）
  'view.singularityNames': ['腕部', '肘部', '肩部'],

  // named poses and models
  'presets.groupLabel': '命名位姿',
  'presets.paper': '论文',
  'presets.label.qz': '零位',
  'presets.label.qr': '就绪',
  'presets.label.qs': '伸直',
  'presets.label.qn': '常规',
  'presets.desc': {
    qA: '论文位姿 A：所有关节为零，前臂朝下',
    qB: '论文位姿 B：手臂沿 +y 方向水平伸直',
    qz: '零位：所有关节为零（与 qA 相同）',
    qr: '就绪：手臂竖直向上',
    qs: '伸直：手臂沿 +x 方向水平伸出',
    qn: '常规：远离所有奇异位形',
  },
  'presets.poseLabel': ({ name, desc }) => `位姿 ${name}：${desc}`,
  'presets.model.used': '表 1（本页采用的关节限位）',
  'presets.model.printed': '按原文印刷的表 1',
  'presets.model.toolbox': ({ name, n }) => `${name}（${n} 个关节）`,
  'presets.model.edited': ({ name, n }) => `编辑后的 D-H 表：${name}（${n} 个关节）`,
  'presets.group.paper': '论文中的 PUMA560',
  'presets.group.toolbox': 'Robotics Toolbox 模型',
  'presets.outside': ({ name, model, list: l }) => `${name} 超出“${model}”的关节限位：${l}。`,
  'presets.switchedClamped': ({ model, list: l }) => `已切换到“${model}”：当前位姿超出其关节限位，${l}。`,
  'presets.switched': ({ model }) => `已切换到“${model}”。`,

  // DH 链面板（chain.js）
  'chain.title': 'D-H 连杆链',
  'chain.modified': '改进 D-H（Craig）',
  'chain.standard': '标准 D-H',
  'chain.eqModified': '式 (1)：Aᵢ = Rot(x, αᵢ₋₁) Trans(x, aᵢ₋₁) Rot(z, θᵢ) Trans(z, dᵢ)。',
  'chain.eqStandard': '标准 D-H 下：Aᵢ = Rot(z, θᵢ) Trans(z, dᵢ) Trans(x, aᵢ) Rot(x, αᵢ)。',
  'chain.allFrames': '显示全部连杆坐标系',
  'chain.note': '当前关节变量下每个连杆的变换矩阵，以及从基坐标系起的连乘：⁰Tₙ = A₁A₂…Aₙ，即工具位姿 T（模型带工具变换时再乘以它）。指向某一连杆，可在视图中看到它的坐标系。',
  'chain.link': ({ i }) => `连杆 ${i}`,
  'chain.revolute': '转动关节',
  'chain.prismatic': '移动关节',
  'chain.offset': '偏置',
  'chain.aLabel': ({ i }) => `连杆变换矩阵 A${i}，4 × 4，逐行`,
  'chain.tLabel': ({ i }) => `坐标系 ${i} 相对于坐标系 0，4 × 4，逐行`,

  // 可编辑的 D-H 表（dhEditor.js）
  'dh.convention': '约定',
  'dh.addJoint': '+ 关节',
  'dh.removeJoint': '− 关节',
  'dh.undo': '撤销',
  'dh.resetTable1': '恢复为表 1',
  'dh.resetPrinted': '按原文印刷的表 1',
  'dh.copyPython': '复制为 Python（DHRobot）',
  'dh.copyMatlab': '复制为 MATLAB（SerialLink）',
  'dh.kind': '关节',
  'dh.editOffset': '偏置',
  'dh.min': '下限',
  'dh.max': '上限',
  'dh.cellLabel': ({ i, param }) => `连杆 ${i}，${param}`,
  'dh.needsNumber': '限位需要一个数。',
  'dh.notNumber': ({ text }) => `“${text}”不是数。`,
  'dh.noClipboard': '浏览器未允许本页使用剪贴板',
  'dh.copied': ({ language }) => `该表已作为 Robotics Toolbox 的 ${language} 代码复制到剪贴板。`,
  // DH table
  'dh.title': 'DH 参数',
  'dh.subtitle': '改进 DH（Craig），论文表 1',
  'dh.offset': 'θ 偏置',
  'dh.limits': '关节限位',
  'dh.errataHead': '勘误。',
  'dh.errata1': '论文将关节 3 的限位印为 −45…225°，这排除了论文自己的位姿 B，因此本页采用 −225…45°（选择“按原文印刷的表 1”可查看差别）；论文中 A',
  'dh.errata2': ' 显示 0.1491，而表 1 中 d',
  'dh.errata3': ' = 0；qB 印刷时缺少逗号：应为 [π/2, 0, −π/2, 0, 0, 0]。',

  // notices
  'notice.dismiss': '关闭提示',
  'notices.label': '提示',

  'url.clamped': ({ list: l }) => `链接中的位姿超出关节限位：${l}。`,

  // joints panel
  'joints.title': '关节',
  'joints.notices': '关节提示',
  'joints.names': ['腰部', '肩部', '肘部', '腕部滚转', '腕部俯仰', '腕部扭转'],
  'joints.clamped': ({ joint, limit, bound }) => `J${joint} 被限制为 ${limit}（其${bound === 'min' ? '下' : '上'}限）`,
  'joints.notNumber': ({ joint, typed, kept }) =>
    `J${joint}：${typed === '' ? '输入框为空' : `“${typed}”`}不是数值；保持 ${kept}。`,
  'joints.boxLabel': ({ joint, name, unit }) => `J${joint} ${name}的数值，单位：${unit}`,
  'joints.sliderLabel': ({ joint, name, unit }) => `J${joint} ${name}（${unit}）`,
  'joints.stopped': ({ joint, reason }) => `J${joint} 在接触处停止：${reason}。`,
  'joints.clampedNotice': ({ list: l }) => `${l}。`,

  // 关节面板的碰撞提示（web/joints.js），来自 robot.selfCollisions；距离已按页面长度单位格式化
  'collision.bodies': {
    floor: '地面', pedestal: '底座', link1: '腰部（连杆 1）', link2: '大臂（连杆 2）',
    link3: '前臂（连杆 3）', link4: '腕部（连杆 4）', link5: '腕部（连杆 5）', link6: '法兰（连杆 6）',
  },
  'collision.contact': ({ a, b, depth }) => `${b}撞入${a}（深 ${depth}）`,
  'collision.near': ({ a, b, gap }) => `${b}距${a}仅 ${gap}`,
  'collision.more': ({ n }) => `另有 ${n} 处`,
  'collision.inContact': ({ list }) => `碰撞：${list.join('；')}。`,
  'collision.nearOnly': ({ list }) => `接近碰撞：${list.join('；')}。`,

  // jog panel
  'jog.title': '点动',
  'jog.subtitle': '工具与关节',
  'jog.modeLabel': '点动方式',
  'jog.mode.step': '单步',
  'jog.mode.hold': '按住',
  'jog.mode.stepTitle': '单步：每次点击或按键移动一个增量',
  'jog.mode.holdTitle': '按住：按住按钮或按键时持续点动，速度 × 倍率',
  'jog.frameLabel': '坐标系',
  'jog.frame.world': '世界',
  'jog.frame.tool': '工具',
  'jog.frame.worldTitle': '世界坐标系：x、y、z 使工具点沿世界（基座）坐标轴移动；滚转、俯仰、偏航使工具绕经过工具点、平行于世界坐标系的 x、y、z 轴转动',
  'jog.frame.toolTitle': '工具坐标系：x、y、z 沿工具自身的坐标轴移动；滚转、俯仰、偏航使工具绕其自身的 x、y、z 轴转动（T · Trans · Rot）',
  'jog.frameName.world': '世界',
  'jog.frameName.tool': '工具',
  'jog.incrementLabel': '增量',
  'jog.incrementTitle': ({ length: l, angle: a }) => `增量：沿轴移动 ${l}，绕轴或关节转动 ${a}`,
  'jog.overrideLabel': '速度倍率',
  'jog.overrideTitle': '调节按住点动的速度，1 到 100 %',
  'jog.overrideValue': ({ percent }) => `${percent} %`,
  'jog.speed': ({ linear, angular }) => `${linear} · ${angular}`,
  'jog.cartTitle.world': '工具 · 世界坐标轴',
  'jog.cartTitle.tool': '工具 · 工具坐标轴',
  'jog.jointsTitle': '关节',
  'jog.axis.x': 'x',
  'jog.axis.y': 'y',
  'jog.axis.z': 'z',
  'jog.axis.roll': '滚转',
  'jog.axis.pitch': '俯仰',
  'jog.axis.yaw': '偏航',
  'jog.jointName': ({ joint }) => `J${joint}`,
  'jog.axisMoveTitle': ({ axis, frame }) => `${axis}：沿${frame}坐标系的 ${axis} 轴`,
  'jog.axisTurnTitle': ({ axis, about, frame }) => `${axis}：绕${frame}坐标系的 ${about} 轴转动，经过工具点`,
  'jog.buttonLabel': ({ move, key }) => (key ? `点动 ${move}（按键 ${key}）` : `点动 ${move}`),
  'jog.tipMoveStep': ({ move, amount, axis, frame, key }) => `${move}：工具点沿${frame}坐标系的 ${axis} 轴移动 ${amount}（按键 ${key}）`,
  'jog.tipMoveHold': ({ move, rate, axis, frame, key }) => `${move}：按住时工具点以 ${rate} 沿${frame}坐标系的 ${axis} 轴移动（按键 ${key}）`,
  'jog.tipTurnStep': ({ move, amount, sign, about, frame, key }) => `${move}：工具绕${frame}坐标系的 ${sign}${about} 轴、经过工具点转动 ${amount}（按键 ${key}）`,
  'jog.tipTurnHold': ({ move, rate, sign, about, frame, key }) => `${move}：按住时工具以 ${rate} 绕${frame}坐标系的 ${sign}${about} 轴、经过工具点转动（按键 ${key}）`,
  'jog.tipJointStep': ({ move, joint, amount }) => `${move}：关节 ${joint} 转动 ${amount}`,
  'jog.tipJointHold': ({ move, joint, rate }) => `${move}：按住时关节 ${joint} 以 ${rate} 转动`,
  'jog.keyPair': ({ plus, minus, axis }) => `${plus}/${minus} ±${axis}`,
  'jog.keysLegend': ({ list: l }) => `按键（文本框、列表或滑块获得焦点时除外）：${l}。按住方式下请按住按键；Esc 停止。`,
  'jog.stopped': ({ move, reason }) => `点动 ${move} 已停止。${reason}`,
  'jog.jointLimit': ({ move, joint, bound, limit }) => `点动 ${move} 已停止：J${joint} 已到达其${bound === 'min' ? '下' : '上'}限 ${limit}。`,
  'jog.failed': ({ move }) => `点动 ${move} 失败；请见下方提示。`,
  'jog.noticesLabel': '点动提示',

  // readout
  'readout.title': '工具位姿',
  'readout.subtitle': ({ n }) => `坐标系 ${n} 相对于坐标系 0`,
  'readout.orientAs': '姿态表示',
  'readout.optEul': 'ZYZ 欧拉角',
  'readout.optNoa': 'n、o、a 向量',
  'readout.position': '位置',
  'readout.orientation': '姿态',
  'readout.vectors': '姿态向量',
  'readout.axis': '轴',
  'readout.copy': '复制',
  'readout.manipulability': '可操作度',
  'readout.singularities': '奇异位形',
  'readout.notices': '工具位姿提示',
  'readout.rpyLabels': ['滚转', '俯仰', '偏航'],
  'readout.orient.rpy-zyx': 'RPY，zyx 顺序：R = Rz(偏航)·Ry(俯仰)·Rx(滚转)',
  'readout.orient.rpy-xyz': 'RPY，xyz 顺序：R = Rx(偏航)·Ry(俯仰)·Rz(滚转)',
  'readout.orient.eul': 'ZYZ 欧拉角：R = Rz(φ)·Ry(θ)·Rz(ψ)',
  'readout.orient.noa': 'R 的各列：法向量 n、方向向量 o（滑动）、接近向量 a',
  'readout.sing.wrist': '腕部',
  'readout.sing.elbow': '肘部',
  'readout.sing.shoulder': '肩部',
  'readout.near': '接近',
  'readout.clear': '远离',
  'readout.chipLabel': ({ name, word, detail }) => `${name}${word}：${detail}`,
  'readout.chipNear': ({ which, why }) => `接近${SING_NAMES[which] ?? which}奇异位形。${why}`,
  'readout.chipClear': ({ which, why }) => `远离${SING_NAMES[which] ?? which}奇异位形。${why}`,
  'readout.wristDetail': ({ angle: a, near }) => `θ5 距奇异位形 ${a}${near ? '（q4、q6 共轴）' : ''}`,
  'readout.elbowDetail': ({ angle: a }) => `距伸直/折叠 ${a}`,
  'readout.shoulderDetail': ({ distance }) => `腕心距肩部平面 ${distance}`,
  'readout.why.wrist': '当 θ5 = 0 或 ±180° 时，J4 与 J6 的轴线重合：只能确定 q4 + q6（或 q4 − q6），'
    + '腕部失去一个转动方向。数值为 |θ5| 距其中较近者的角度。',
  'readout.why.elbow': '前臂沿上臂伸直或折回上臂时，腕心位于工作空间的边界上，不能沿手臂方向移动；'
    + '肘上与肘下两种构型在此相遇。数值为肘部角度距两者中较近者的角度。',
  'readout.why.shoulder': '腕心位于肩部平面（经过 J1 轴线并沿肩部偏置方向的竖直平面）内时，左肩与右肩两种构型相遇，'
    + 'J1 不能使腕心侧向移动。数值为腕心到该平面的水平距离（不是到 J1 轴线的距离）。',
  'readout.copied': '已将 T（全精度，每行一行）复制到剪贴板。',
  'readout.copyRefused': '浏览器拒绝访问剪贴板：矩阵已选中，请按 Ctrl+C（⌘C）复制。',
  'readout.matrixLabel': '齐次变换矩阵 T，4 × 4，逐行',
  'readout.matrixRows': ['第 1 行（x）', '第 2 行（y）', '第 3 行（z）', '第 4 行'],
  'readout.matrixCols': ['n', 'o', 'a', 'p'],
  'readout.singular': '奇异',
  'readout.singularTitle': '此处雅可比矩阵降秩（|det J| 小于 1e-12）：手臂无法使工具沿某个方向运动。',

  // plots
  'plots.time': '时间 (s)',
  'plots.jointAngle': ({ unit }) => `关节角 (${unit})`,
  'plots.jointVelocity': ({ unit }) => `关节速度 (${unit}/s)`,
  'plots.tip': ({ unit }) => `末端位置 (${unit})`,
  'plots.loadFailed': ({ file, detail }) => `无法加载绘图库（${file}）：${detail}`,
  'plots.drawFailed': ({ detail }) => `无法绘制曲线：${detail}`,

  // trajectory
  'traj.title': '轨迹 A → B',
  'traj.subtitle': '论文第 5 步',
  'traj.paper': '论文 A→B',
  'traj.fromCurrent': '取当前位姿',
  'traj.duration': '时长',
  'traj.step': '步长',
  'traj.samples': '采样',
  'traj.optColon': '0:步长:T（MATLAB）',
  'traj.optExact': '恰好结束于 T',
  'traj.profileLabel': '速度曲线',
  'traj.profile.quintic': '五次多项式（jtraj）',
  'traj.profile.trapezoidal': '梯形（mtraj）',
  'traj.play': '播放',
  'traj.pause': '暂停',
  'traj.stop': '停止',
  'traj.scrubLabel': '轨迹采样点',
  'traj.figure5': '图 5',
  'traj.figure6': '图 6',
  'traj.figure7': '图 7',
  'traj.exportCsv': '导出 CSV',
  'traj.fig8': '图 8（末端路径）绘制在三维视图中。点击曲线可跳到该采样点。',
  'traj.notices': '轨迹提示',
  'traj.summaryColon': ({ n, step, duration, profile, arrives, short }) =>
    `按 MATLAB 的 0:${step}:${duration} 采样 ${n} 个点，${profile}；手臂在 t = ${arrives} s 到达 B${short
      ? `——冒号区间未到 ${duration} s 就结束，工具箱按 max(t) 缩放运动` : ''}。`,
  'traj.summaryExact': ({ n, step, duration, profile, arrives, lastStep }) =>
    `${n} 个采样点，恰好结束于 T = ${duration} s（每 ${step} s 一个${lastStep ? `，最后一步 ${lastStep} s` : ''}），${profile}；手臂在 t = ${arrives} s 到达 B。`,
  'traj.poseOption': ({ name, label, hint }) => `${name} — ${label}${hint ? `（${hint}）` : ''}`,
  'traj.captured': '捕获的位姿',
  'traj.capturedAt': ({ end }) => `捕获的位姿（${end}）`,
  'traj.setToCurrent': ({ end }) => `${end} 已设为当前位姿。`,
  'transport.approach': ({ t, of }) => `从机械臂当前位置趋近起点：t = ${t} s / ${of} s`,
  'transport.refused': ({ reason }) => `机械臂无法从当前位置移到那里：${reason}`,
  'traj.time': ({ t, of, k, n }) => `t = ${t} s / ${of} s · 第 ${k} 个采样点，共 ${n} 个`,
  'traj.exported': ({ n, file }) => `已将 ${n} 个采样点导出为 ${file}（国际单位：s、rad、rad/s、rad/s²、m）。`,
  'traj.outside': ({ count, n, from, joints }) =>
    `${n} 个采样点中有 ${count} 个（从 t = ${from} s 起）在 ${joints} 处超出此模型的关节限位；手臂在那里停在限位处。`,
  'traj.durationPositive': '时长必须是正的秒数。',
  'traj.stepPositive': '步长必须是正的秒数。',
  'traj.stepTooLong': '步长不能大于时长。',
  'traj.tooMany': ({ max }) => `采样点超过 ${max} 个；请使用更大的步长。`,
  'traj.planFailed': ({ detail }) => `无法规划该运动：${detail}`,

  // inverse kinematics
  'ik.title': '逆运动学',
  'ik.subtitle': '论文第 4 步',
  'ik.modeLabel': '目标给定方式',
  'ik.modeFields': '位置 + RPY',
  'ik.modeMatrix': '4×4 矩阵',
  'ik.field.x': 'x',
  'ik.field.y': 'y',
  'ik.field.z': 'z',
  'ik.field.roll': '滚转',
  'ik.field.pitch': '俯仰',
  'ik.field.yaw': '偏航',
  'ik.rpyNote': 'RPY 按 zyx 顺序，与位姿读数一致：R = Rz(偏航)·Ry(俯仰)·Rx(滚转)。',
  'ik.matrixLabel': 'T，16 个数，逐行输入（可用空格、逗号、分号或方括号分隔）',
  'ik.useCurrent': '取当前位姿',
  'ik.solve': '求解',
  'ik.ghost': '显示目标与各组解',
  'ik.ghostOutside': ({ config, joints }) => `解“${config}”超出关节限位（${joints}），无法应用。`,
  'ik.configuration': '构型',
  'ik.apply': '应用',
  'ik.valuesIn': '关节值单位：',
  'ik.valuesNote': '。列出的每个解都能复现目标 T。',
  'ik.notices': '逆运动学提示',
  'ik.numericLabel': '由数值解法求得（该机械臂没有封闭解）',
  'ik.configWords': { l: '左肩', r: '右肩', u: '肘上', d: '肘下', n: '腕部不翻转', f: '腕部翻转' },
  'ik.matrixNotNumber': ({ bad }) => `矩阵中的“${bad}”不是数值。`,
  'ik.matrixCount': ({ count }) => `4×4 的 T 需要 16 个数（逐行）；这里有 ${count} 个。`,
  'ik.fieldNotNumber': ({ field, typed }) => `${field}：${typed ? `“${typed}”` : '空白'}不是数值。`,
  'ik.wristNoteNoFlip': 'q5 ≈ 0：只能确定 q4 + q6；q4 保持当前值。',
  'ik.wristNoteFlip': 'q5 ≈ 0：只能确定 q4 + q6；这是腕部翻转的解，因此 q4 为当前值 + 180°。',
  'ik.inLimits': '在限位内',
  'ik.outside': ({ joints }) => `超限：${joints}`,
  'ik.outsideTitle': ({ joints }) => `在 ${joints} 处超出关节限位`,
  'ik.wristSingular': '腕部奇异',
  'ik.current': '当前',
  'ik.applyLabel': ({ n, config, label }) => `应用第 ${n} 个解，${config}：${label}`,
  'ik.solved': ({ count, inside }) => `${count} 个解，其中 ${inside} 个在关节限位内（离当前位姿最近的在前）。`,
  'ik.solvedAgain': ({ model }) => `已按“${MODEL_NAMES[model] ?? model}”重新求解：`,
  'ik.ghostsCleared': '机械臂已移动：重影机械臂已隐藏，再次求解即可显示。',
  'ik.applyClamped': ({ list: l }) => `该解超出此模型的关节限位：${l}。`,
  'ik.notTransformHint': '旋转部分的元素需要约 7 位有效数字；也可以改为输入 x、y、z 和 RPY。',

  // taught points
  'points.title': '示教点',
  'points.subtitle': '用于编写程序的位姿',
  'points.teach': '示教',
  'points.teachTitle': '将当前关节角记录为下一个示教点（P1、P2、…）',
  'points.addPaper': '添加 qA、qB',
  'points.addPaperTitle': '将论文的位姿 A 和 B 添加为示教点',
  'points.addedPaper': ({ names }) => `已添加 ${names.join(' 和 ')}。`,
  'points.empty': '还没有示教点：移动手臂，然后按“示教”。',
  'points.listLabel': '示教点',
  'points.notices': '示教点提示',
  'points.nameLabel': ({ index }) => `第 ${index} 个示教点的名称`,
  'points.taught': ({ name }) => `已在当前位姿示教 ${name}。`,
  'points.renamed': ({ from, to }) => `已将 ${from} 重命名为 ${to}。`,
  'points.deleted': ({ name }) => `已删除 ${name}。`,
  'points.deletedStart': ({ name, start }) => `已删除 ${name}；程序现在从 ${start} 开始。`,
  'points.nameEmpty': '示教点的名称至少要有一个字符。',
  'points.nameTooLong': ({ max }) => `示教点名称最多 ${max} 个字符。`,
  'points.nameTaken': ({ name }) => `已有名为“${name}”的示教点；名称必须唯一。`,
  'points.tooMany': ({ max }) => `一个程序最多 ${max} 个示教点。`,
  'points.inUse': ({ name, moves }) =>
    `${name} 是运动指令 ${moves.join('、')} 的目标；请先修改或删除${moves.length > 1 ? '这些指令' : '该指令'}。`,
  'points.configTitle': ({ config }) => {
    const words = { l: '左肩', r: '右肩', u: '肘上', d: '肘下', n: '腕部不翻转', f: '腕部翻转' };
    return `构型 ${config}：${[...config].map((c) => words[c] ?? c).join('，')}`;
  },
  'points.inLimits': '在限位内',
  'points.inLimitsTitle': '每个关节都在此模型的关节限位内。',
  'points.outside': ({ joints }) => `超限：${joints.map((j) => `J${j}`).join('、')}`,
  'points.outsideTitle': ({ joints }) =>
    `${joints.map((j) => `J${j}`).join('、')} 超出此模型的关节限位；手臂无法到达此示教点。`,
  'points.singWrist': '腕部',
  'points.singElbow': '肘部',
  'points.singShoulder': '肩部',
  'points.near': ({ list: l }) => `接近${l.join('、')}`,
  'points.nearTitle': ({ list: l }) => `接近${l.join('、')}奇异位形：经过此处的直线运动可能失败。`,
  'points.clear': '远离奇异',
  'points.clearTitle': '远离腕部、肘部和肩部奇异位形。',
  'points.goTo': '前往',
  'points.goToTitle': () => '将手臂移到此示教点：从当前位姿出发、以程序的速度进行的关节运动（MoveJ），像程序一样检查并播放',
  'points.goToBlocked': ({ name, reason }) => `手臂无法从此处移到 ${name}：${reason}`,
  'points.goToLabel': ({ name }) => `前往 ${name}`,
  'points.up': ({ name }) => `上移 ${name}`,
  'points.down': ({ name }) => `下移 ${name}`,
  'points.delete': ({ name }) => `删除 ${name}`,
  'points.alreadyThere': ({ name }) => `手臂已在 ${name}。`,
  'points.goToOutside': ({ name, list: l }) => `${name} 超出此模型的关节限位（${l}）；手臂停在限位处。`,

  // program
  'program.title': '程序',
  'program.subtitle': '示教点之间的运动',
  'program.start': '起点',
  'program.noPoints': '没有示教点',
  'program.listLabel': '运动指令',
  'program.notices': '程序提示',
  'program.empty': '还没有运动指令：请添加 MoveJ、MoveL 或 Wait。',
  'program.addLabel': '添加运动指令',
  'program.addMoveJ': '+ MoveJ',
  'program.addMoveJTitle': '添加到某个示教点的关节运动（五次多项式 jtraj）',
  'program.addMoveL': '+ MoveL',
  'program.addMoveLTitle': '添加工具到某个示教点的直线运动',
  'program.addWait': '+ Wait',
  'program.addWaitTitle': '添加一段原地停留',
  'program.needPoint': '请先示教一个点。',
  'program.tooMany': ({ max }) => `一个程序最多 ${max} 条运动指令。`,
  'program.typeMoveJ': 'MoveJ',
  'program.typeMoveL': 'MoveL',
  'program.typeWait': 'Wait',
  'program.typeLabel': ({ move }) => `第 ${move} 条运动指令的类型`,
  'program.targetLabel': ({ move }) => `第 ${move} 条运动指令的目标示教点`,
  'program.durationLabel': ({ move }) => `第 ${move} 条运动指令的时长（秒）`,
  'program.hold': '停留',
  'program.seconds': 's',
  'program.up': ({ move }) => `上移第 ${move} 条运动指令`,
  'program.down': ({ move }) => `下移第 ${move} 条运动指令`,
  'program.delete': ({ move }) => `删除第 ${move} 条运动指令`,
  'program.badDuration': ({ move, typed, min, max }) =>
    `第 ${move} 条运动指令：${typed === '' ? '输入框为空' : `“${typed}”`}不是时长；请用 ${min} 到 ${max} s。`,
  'program.check': '检查',
  'program.checkTitle': '在运行前规划程序并找出所有问题；此后每次编辑都会重新检查',
  'program.speed': ({ unit }) => `关节速度限值（${unit}）`,
  'program.speedOff': '关闭',
  'program.badSpeed': ({ typed }) => `“${typed}”不是速度；请输入正数，或留空以不检查速度。`,
  'program.nothingToCheck': '没有可检查的内容：请先示教点并添加运动指令。',
  'program.statusEmpty': '请添加运动指令，然后检查。',
  'program.statusUnchecked': '未检查：运行前请先按“检查”。',
  'program.statusChecking': '正在检查…',
  'program.statusOk': ({ count, total }) => `已检查：${count} 条运动指令，${total} s，没有问题。可以运行。`,
  'program.statusWarn': ({ warnings, count, total }) =>
    `已检查：${count} 条运动指令，${total} s，${warnings} 个警告。可以运行。`,
  'program.statusBad': ({ errors: n, moves, count }) =>
    `已检查：${moves > 0 ? `${count} 条运动指令中的 ${moves} 条有 ` : ''}${n} 个错误。修正后才能运行。`,
  'program.moveOk': '正常',
  'program.at': ({ t }) => `在 t = ${t} s`,
  'program.jump': '显示',
  'program.jumpLabel': ({ t }) => `显示手臂在 t = ${t} s 时的位姿`,
  'program.jumpedClamped': ({ t, list: l }) => `在 t = ${t} s 时规划超出关节限位；手臂显示在限位处（${l}）。`,
  'program.otherRobot': ({ program, robot }) => `该程序是在 ${program} 上示教的，而示教器当前驱动的是 ${robot}：请先在模型列表中选择 ${program}。`,
  'program.more': ({ n }) => `另有 ${n} 个问题`,
  'program.run': '运行',
  'program.pause': '暂停',
  'program.runNeedsMoves': '请先添加运动指令。',
  'program.runNeedsCheck': '请检查程序；没有错误后即可运行。',
  'program.step': '单步',
  'program.stepTitle': '播放到当前运动指令结束',
  'program.stop': '停止',
  'program.stopTitle': '停止并回到起点',
  'program.speedFactor': '播放速度',
  'program.loop': '循环',
  'program.scrubLabel': '程序时间',
  'program.approach': ({ to, duration }) => `从手臂当前位置到 ${to} 的关节运动（MoveJ），${duration} s（运行前先进行的趋近）`,
  'program.time': ({ t, of, move, moves }) => `t = ${t} s / ${of} s · 第 ${move} 条运动指令，共 ${moves} 条`,
  'program.goToTime': ({ name, t, of }) => `正在前往 ${name}：t = ${t} s / ${of} s`,
  'program.figure': ({ n }) => `图 ${n}`,
  'program.fig5': '关节位置',
  'program.fig6': '关节速度',
  'program.fig7': '末端位置',
  'program.fig8': '虚线标出一条运动指令结束、下一条开始的位置。图 8（末端路径）绘制在三维视图中。点击曲线可显示手臂在该时刻的位姿。',
  'program.export': '导出',
  'program.exportTitle': '将示教点和运动指令下载为程序文件（.json）',
  'program.exported': ({ file, points, moves }) => `已将 ${points} 个示教点和 ${moves} 条运动指令导出为 ${file}。`,
  'program.import': '导入…',
  'program.importTitle': '读取程序文件（.json）；它将替换当前的示教点和运动指令',
  'program.imported': ({ file, points, moves }) => `已导入 ${file}：${points} 个示教点，${moves} 条运动指令。`,
  'program.importFailed': ({ file, detail }) => `无法导入 ${file}，未做任何更改：${detail}`,
  'program.importTooBig': ({ file, max }) => `无法导入 ${file}：文件大于 ${max} MB。`,
  'program.exportPython': '导出为 Python',
  'program.exportMatlab': '导出为 MATLAB',
  'program.scriptTitle': '下载一个计算相同运动的 Robotics Toolbox 脚本',
  'program.exportedScript': ({ file }) => `已导出 ${file}。`,
  'program.scriptFailed': ({ detail }) => `无法生成脚本：${detail}`,
  'program.clear': '清空',
  'program.clearConfirm': '全部清空？请再点一次',
  'program.cleared': '已清空示教点和程序。',
  'program.restoreIgnored': ({ detail }) => `无法读取保存在此浏览器中的程序，已忽略：${detail}`,
  'program.storageUnavailable': ({ detail }) => `此浏览器不允许页面保存程序（${detail}）；请导出以保存。`,
  'program.saveFailed': ({ detail }) => `无法在此浏览器中保存程序（${detail}）；请导出以保存。`,
  'program.framedNotSaved': '在课程页面中，程序只留在此框架内，不会保存在此浏览器中；请导出以保存。',
};

export default { lang: 'zh', fullStop: '。', errors, text };
