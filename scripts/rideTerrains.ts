// Writes the three terrains of the paper's gamepad snowboarder (Zhao & van de Panne 2005, section
// 4.3: "a shallow slope with a series of flags to steer around; a shallow slope with a series of
// small jump ramps and a shallow slope leading to a drop-off into a steeper slope. All three of
// these terrains are bounded on their left and right edges by quarter-pipes"):
//   public/models/scenes/ride-flags.json, ride-ramps.json, ride-dropoff.json
// Run: npx tsx scripts/rideTerrains.ts. The output is deterministic (no clock, no randomness; the
// seams are computed with the loader's own detmath trigonometry), so rerunning it rewrites the same
// bytes. Numbers tagged [V], [D] and [U] follow ../shared/research/snow-sports-data.md (copied from
// a source, derived, unverified default); the paper gives no dimensions for these terrains.
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { sweepLineFromSegments } from '../web/src/model/scene';

const DEG = Math.PI / 180;

export type Segment = { length: number; slope: number } | { radius: number; to: number };
export type Vec3 = [number, number, number];

// --- The cross-section: a flat run between two quarter-pipes -----------------------------------

/** Wall height above the riding surface: 3.5 m, between the 1996 recommended pipe's 3 m and the
 *  18 ft pipe's 5.4 m (notes 3.1 [V]); a 2005-era pipe was 3-5.4 m (notes 3.1), and these are the
 *  side walls of a slope, not a competition pipe. */
export const WALL = 3.5;
/** The vertical at the top of each wall (0.2 m in both pipe standards, notes 3.1 [V]). */
export const VERTICAL = 0.2;
/** Quarter-circle transition of radius wall - vertical (the notes' derived rule, 3.1 [D]). */
export const TRANSITION = WALL - VERTICAL;
/** The riding surface between the transitions: 30 m, the wide end of 20-30 m [U]: a gliding rider's
 *  heading settles a few degrees off the fall line as it crouches at the start (measured: 2-4
 *  degrees), which 30 m keeps on the flat for the first 20 s and more; room for a carved turn of the
 *  7.5 m sidecut (notes 4.1 [U]) on each side of the gates. */
export const FLAT = 30;
/** Decks beyond the copings, 3 m like the half-pipe's [U]; there is no ground beyond them. */
export const DECK = 3;
/** The section's outer edge, x = -(flat / 2 + transition + deck). */
export const HALF_WIDTH = FLAT / 2 + TRANSITION + DECK;

export const SECTION = {
  start: [-HALF_WIDTH, WALL] as [number, number],
  segments: [
    { length: DECK, slope: 0 },
    { length: VERTICAL, slope: -90 },
    { radius: TRANSITION, to: 0 },
    { length: FLAT, slope: 0 },
    { radius: TRANSITION, to: 90 },
    { length: VERTICAL, slope: 90 },
    { length: DECK, slope: 0 },
  ] as Segment[],
};

// --- The path, as the loader draws it (web/src/model/scene.ts, sweepLineFromSegments) ----------

/** A sweep's straights are drawn in pieces of at most 5 m, its arcs in steps of at most 3 degrees. */
const PIECE = 5;
const STEP = 3 * DEG;

/** Points a segment adds to a drawn line (an arc that does not turn adds none). */
function pointsOf(s: Segment, slopeBefore: number): number {
  if ('length' in s) return Math.max(1, Math.ceil(s.length / PIECE));
  const turn = Math.abs(s.to - slopeBefore) * DEG;
  return turn === 0 ? 0 : Math.max(1, Math.ceil(turn / STEP - 1e-9));
}

/** The polyline [z, y] of a drawn path: the loader's own (sweepLineFromSegments), so a piece's end
 *  is the next piece's start to the bit. */
export function drawPath(start: [number, number], segments: Segment[]): [number, number][] {
  return sweepLineFromSegments({ start, segments }) as [number, number][];
}

/** Section points: 1 + 1 (deck) + 1 (vertical) + 30 (arc) + 6 (the 30 m flat) + 30 + 1 + 1 = 71. */
export const SECTION_POINTS = drawPath(SECTION.start, SECTION.segments).length;
/** The most path points one sweep may have: 3 x (vertices + triangles) within the core's build
 *  buffer of 65536 doubles, vertices ns x np and triangles 2 (ns - 1)(np - 1). */
export const MAX_PATH_POINTS = (() => {
  const ns = SECTION_POINTS;
  let np = 2;
  while (3 * (ns * (np + 1) + 2 * (ns - 1) * np) <= 65536) np++;
  return np;
})();

type Piece = { start: [number, number]; segments: Segment[] };

/** Pieces of at most maxPoints path points each, filled in order; undefined if some arc cannot be
 *  reached by splitting a straight before it. */
function fill(start: [number, number], segments: Segment[], maxPoints: number): Piece[] | undefined {
  const pieces: Piece[] = [];
  let cur: Segment[] = [];
  let count = 1;
  let slope = 0;
  let at = start;
  const close = () => {
    pieces.push({ start: at, segments: cur });
    const drawn = drawPath(at, cur);
    at = drawn[drawn.length - 1];
    cur = [];
    count = 1;
  };
  const queue = [...segments];
  while (queue.length > 0) {
    const s = queue.shift()!;
    const n = pointsOf(s, slope);
    if (count + n <= maxPoints) {
      cur.push(s);
      count += n;
      slope = 'length' in s ? s.slope : s.to;
      continue;
    }
    if ('length' in s && count < maxPoints) {
      // Whole 5 m pieces of the straight fill this piece; the rest starts the next.
      const room = maxPoints - count;
      cur.push({ length: room * PIECE, slope: s.slope });
      queue.unshift({ length: s.length - room * PIECE, slope: s.slope });
      close();
      continue;
    }
    // The next piece must start with a straight: end this one a 5 m piece before the end of its
    // last straight long enough to split, and start the next with the rest of it.
    let last = -1;
    for (let i = cur.length - 1; i >= 0 && last < 0; i--) {
      const c = cur[i];
      if ('length' in c && c.length > PIECE) last = i;
    }
    if (last < 0) return undefined;
    const st = cur[last] as { length: number; slope: number };
    const tail = cur.splice(last);
    const keep = (Math.ceil(st.length / PIECE) - 1) * PIECE;
    cur.push({ length: keep, slope: st.slope });
    close();
    queue.unshift({ length: st.length - keep, slope: st.slope }, ...tail.slice(1), s);
    slope = st.slope;
    if (drawPath([0, 0], [queue[0], ...tail.slice(1), s]).length > maxPoints) return undefined;
  }
  if (cur.length > 0) close();
  return pieces;
}

/**
 * Splits a path into as few pieces as fit the build buffer, of about equal size, every piece
 * starting with a straight (a drawn line's first arc turns from the slope of the straight before
 * it) at the exact end of the one before: the same section on consecutive path pieces, so there is
 * no step at a seam.
 */
export function splitPath(start: [number, number], segments: Segment[], limit = MAX_PATH_POINTS): Piece[] {
  const total = drawPath(start, segments).length;
  const fewest = Math.ceil((total - 1) / (limit - 1));
  for (let max = Math.ceil((total - 1) / fewest) + 1; max < limit; max++) {
    const pieces = fill(start, segments, max);
    if (pieces && pieces.length === fewest) return pieces;
  }
  const pieces = fill(start, segments, limit);
  if (!pieces) throw new Error('the path cannot be split at its straights');
  return pieces;
}

/** The riding surface's height at z on the flat (the path: linear between its drawn points). */
export function pathHeight(points: [number, number][], z: number): number {
  for (let i = 1; i < points.length; i++) {
    const [z0, y0] = points[i - 1], [z1, y1] = points[i];
    if (z <= z1) return y0 + ((y1 - y0) * (z - z0)) / (z1 - z0);
  }
  throw new Error(`z = ${z} is beyond the path's end`);
}

// --- What the three terrains share -------------------------------------------------------------

/** The start: a flat deck 3 m long (as the half-pipe's: pitch cannot tilt a sideways board along a
 *  slope), a rollover of R 6 m into a 6 m drop-in at 15 degrees, and an arc of R 30 m onto the run's
 *  slope: some 2.5 m of drop, so the rider moves off at once and glides at 7 m/s after 5 s
 *  (measured) rather than creeping up to speed on the shallow slope [U]. */
export const START_DECK = 3;
function startSegments(runSlope: number): Segment[] {
  return [
    { length: START_DECK, slope: 0 },
    { radius: 6, to: -15 },
    { length: 6, slope: -15 },
    { radius: 30, to: -runSlope },
  ];
}

/** The end: an arc of R 60 m to an 80 m flat run-out, where friction and drag take a 13 m/s rider
 *  down to about 6 m/s, then a stop bank, R 20 m up to 20 degrees for 15 m (6.3 m of rise: it stops
 *  a rider of up to 11 m/s), so a rider who is still moving turns back instead of riding off the
 *  end [U]. */
function endSegments(): Segment[] {
  return [
    { radius: 60, to: 0 },
    { length: 80, slope: 0 },
    { radius: 20, to: 20 },
    { length: 15, slope: 20 },
  ];
}

/** Physics as the half-pipe's (halfpipe-18ft.json). */
const PHYSICS = { dt: 0.002, gravity: -9.81, contactErp: 0.2, contactCfm: 1e-5, jointErp: 0.6, maxSpeed: 60, solverIterations: 20 };

/** As the half-pipe's (halfpipe-18ft.json): the board's base on snow with the edge model, clothing. */
const CONTACT_MATERIALS = [
  {
    material: 'board base', surface: 'snow', friction: { along: 0.04, across: 0.4 }, axis: [1, 0, 0], softErp: 0.2, softCfm: 0.0001,
    edge: { hold: 3, blend: [5, 15], catch: { slip: 0.5, angle: 3, friction: 3 } },
  },
  { material: 'clothing', surface: 'snow', friction: 0.3, softErp: 0.2, softCfm: 0.0001 },
];

/** The half-pipe's touchdown sensor, so the jumps can be judged. */
const TOUCHDOWN = { bodyAxis: { from: ['foot_l', 'foot_r'], to: 'head' }, landing: ['board'], minAir: 0.3, window: 1 };

/** The paper's stabilizing force (section 4.2), on from the start, against the apparent vertical
 *  (what a rider balances against on a quarter-pipe's wall). */
const STABILIZER = {
  kind: 'lean', body: 'pelvis', ankles: ['foot_l', 'foot_r'], board: 'board', axis: [1, 0, 0],
  kp: 1500, kd: 150, maxForce: 250, vertical: 'apparent', target: 'balance', on: true,
};

/** Behind (uphill, -z) and above the rider, the run going along +z. */
/** A chase camera: 8 m behind the rider along his heading, 3 m up, looking 0.8 s of travel ahead. */
const CAMERA = { follow: 'pelvis', offset: [0, 3, -8], fov: 55, lag: 0.15, chase: 0.8 };

const COMMON_DESCRIPTION = `The cross-section, the same all along: a ${FLAT} m flat riding surface between two quarter-pipes, each a quarter-circle transition of R ${TRANSITION} m (wall height less the vertical, the research notes' rule, 3.1) topped by a ${VERTICAL} m vertical, so the copings stand ${WALL} m above the flat (between the 1996 recommended pipe's 3 m and the 18 ft pipe's 5.4 m), with ${DECK} m decks beyond them and no ground beyond the decks; the section is sheared along the path, not turned square to it, so the verticals are vertical. The path starts with a ${START_DECK} m flat start deck, a rollover of R 6 m into a 6 m drop-in at 15 degrees and an arc of R 30 m onto the run, and ends with an arc of R 60 m to an 80 m flat run-out and a stop bank rising 6.3 m at up to 20 degrees. The run is drawn as several sweeps, each within the core's build buffer, meeting end to end with the same section. The rider starts on the start deck, sideways: yaw -90 puts a regular rider's nose down the run (+z), the board's base 0.05 m above the deck, the board's middle 0.8 m onto the rollover, so it moves off at once. Physics, contact materials (board base on snow with the edge model, clothing on snow), touchdown sensor and air as the 18 ft half-pipe's; the paper's lean stabilizer on from the start, against the apparent vertical and holding the lean the balance target asks for (so the lean stick edges the board: the rider steers).`;

interface Built {
  id: string;
  name: string;
  description: string;
  path: Segment[];
  scenery?: object[];
  course?: object;
}

function sceneFile(b: Built): object {
  const pieces = splitPath([0, 0], b.path);
  const statics: object[] = pieces.map((p, i) => ({
    name: `run ${i + 1} of ${pieces.length}`,
    shape: 'sweep',
    section: SECTION,
    path: p,
    center: [0, 0, 0],
    friction: 0.3,
    surface: 'snow',
    color: '#eef3f8',
  }));
  return {
    format: 'airtime-scene',
    version: 1,
    id: b.id,
    name: b.name,
    sport: 'ride',
    description: b.description,
    character: 'characters/snowboarder.json',
    palette: 'palettes/ride.json',
    physics: PHYSICS,
    duration: 120,
    placements: {
      start: { position: [0, 0.05, START_DECK + 0.8], yaw: -90, pitch: 0, run: [0, 0, 1] },
    },
    defaultPlacement: 'start',
    statics,
    contactMaterials: CONTACT_MATERIALS,
    touchdown: TOUCHDOWN,
    stabilizer: STABILIZER,
    ...(b.course ? { course: b.course } : {}),
    scenery: b.scenery ?? [],
    air: { density: 1.2 },
    camera: CAMERA,
  };
}

// --- 1. Flags -----------------------------------------------------------------------------------

/** 7 degrees: shallow (pure carving needs a slope below a critical 8-20 degrees, notes 4.3 [V]),
 *  and a gliding rider settles near 13-14 m/s on it, so 800 m of it take about a minute. */
export const FLAGS_SLOPE = 7;
export const FLAGS_RUN = 800;
/** 16 gates, 42 m apart down the run from 100 m (after the drop-in, once the rider moves at some
 *  10 m/s): about 3 s between gates at speed, each gate's middle 5 m to alternate sides of the centre
 *  line, so the rider swings 10 m across in 42 m, turns of the 7.5 m sidecut carving radius or wider
 *  [U]. Each gate 5 m between its poles (giant-slalom-like, the sources silent) [U]. */
export const GATES = 16;
const GATE_FIRST = 100, GATE_SPACING = 42, GATE_OFFSET = 5, GATE_WIDTH = 5;
/** A pole: 5 cm square, 1.6 m tall, as flags are drawn (scenery only: the rider rides through it). */
const POLE: Vec3 = [0.05, 1.6, 0.05];
const RED = '#d62828', BLUE = '#1d4ed8';

function flags(): Built {
  const path: Segment[] = [...startSegments(FLAGS_SLOPE), { length: FLAGS_RUN, slope: -FLAGS_SLOPE }, ...endSegments()];
  const drawn = drawPath([0, 0], path);
  const gates: { left: Vec3; right: Vec3 }[] = [];
  const scenery: object[] = [];
  for (let g = 0; g < GATES; g++) {
    const z = GATE_FIRST + g * GATE_SPACING;
    const y = pathHeight(drawn, z);
    // Going down +z the rider's left is +x; gate 1 to the left of the centre line, then alternating.
    const mid = g % 2 === 0 ? GATE_OFFSET : -GATE_OFFSET;
    const left: Vec3 = [mid + GATE_WIDTH / 2, y, z], right: Vec3 = [mid - GATE_WIDTH / 2, y, z];
    gates.push({ left, right });
    const color = g % 2 === 0 ? RED : BLUE;
    for (const [side, foot] of [['left', left], ['right', right]] as const) {
      scenery.push({ name: `gate ${g + 1} ${side} pole`, size: POLE, center: [foot[0], foot[1] + POLE[1] / 2, foot[2]], color });
    }
  }
  return {
    id: 'ride-flags',
    name: 'Ride: flags',
    description: `A shallow slope with a series of flags to steer around (the paper's section 4.3, Figure 10), bounded left and right by quarter-pipes. The run: ${FLAGS_RUN} m at ${FLAGS_SLOPE} degrees (shallow, below the 8-20 degrees under which pure carving is possible, research notes 4.3; a gliding rider settles near 13-14 m/s on it, so the run takes over a minute). ${GATES} gates (course.gates, drawn as red and blue poles 1.6 m tall), ${GATE_SPACING} m apart from ${GATE_FIRST} m down the run, each ${GATE_WIDTH} m wide with its middle ${GATE_OFFSET} m to alternate sides of the centre line, the first to the rider's left (+x): chosen where the sources are silent, so that the rider swings 10 m across in ${GATE_SPACING} m, about 3 s at speed. ${COMMON_DESCRIPTION}`,
    path,
    course: { gates },
    scenery,
  };
}

// --- 2. Ramps -----------------------------------------------------------------------------------

/** 5 degrees, shallower than the flags: a glider reaches the first kicker near 10 m/s and the later
 *  ones at 12-13 m/s (each landing's drop feeds the speed), within the 10-14 m/s the kickers are
 *  shaped for [D, a point mass with the glide's drag]. */
export const RAMPS_SLOPE = 5;
/** The first kicker 240 m down the slope, past the 140 m a rider glides in the first 20 s [U]. */
const RAMPS_FIRST = 240;
/** Then a kicker every 100 m of slope after the last landing [U]. */
const RAMPS_BETWEEN = 100;
export const KICKERS = 5;
/** A table-top across the run, shaped with a point-mass flight (no lift, the drag of the glide):
 *  a transition of R 12 m from the slope up to a 20 degree lip (0.5 m straight), 1.34 m above the
 *  slope's line; an 8 m table at the slope; a knuckle of R 12 m over to a 16 m landing at 25 degrees;
 *  R 40 m back to the slope. Riders at 10-14 m/s land on the landing with the speed across it of a
 *  drop of at most 1.4 m, slower ones on the table [D, method in the description]. The lip's R 12 m
 *  keeps the load on the transition at 2-2.4 g for 11-13 m/s [D]. */
const KICKER = { transition: 12, lip: 20, lipLength: 0.5, table: 8, knuckle: 12, landing: 25, landingLength: 16, outrun: 40 };

function kicker(slope: number): Segment[] {
  const k = KICKER;
  return [
    { radius: k.transition, to: k.lip },
    { length: k.lipLength, slope: k.lip },
    { length: k.table, slope: -slope },
    { radius: k.knuckle, to: -k.landing },
    { length: k.landingLength, slope: -k.landing },
    { radius: k.outrun, to: -slope },
  ];
}

/** The lip's height above the line of the slope that leads to it (1.34 m). */
function lipHeight(slope: number): number {
  const drawn = drawPath([0, 0], [{ length: 10, slope: -slope }, ...kicker(slope)]);
  return Math.max(...drawn.map(([z, y]) => y + z * Math.tan(slope * DEG)));
}

function ramps(): Built {
  const path: Segment[] = [...startSegments(RAMPS_SLOPE), { length: RAMPS_FIRST, slope: -RAMPS_SLOPE }];
  for (let i = 0; i < KICKERS; i++) path.push(...kicker(RAMPS_SLOPE), { length: RAMPS_BETWEEN, slope: -RAMPS_SLOPE });
  path.push(...endSegments());
  const k = KICKER;
  return {
    id: 'ride-ramps',
    name: 'Ride: ramps',
    description: `A shallow slope with a series of small jump ramps (the paper's section 4.3, Figure 1), bounded left and right by quarter-pipes. The run: ${RAMPS_SLOPE} degrees, with ${KICKERS} table-top kickers across its whole width (the walls and decks rise with them), the first ${RAMPS_FIRST} m down the slope, each landing followed by ${RAMPS_BETWEEN} m of slope; a gliding rider reaches the first near 10 m/s and the later ones at 12-13 m/s, each landing's drop feeding the speed. Each: a transition of R ${k.transition} m up to a ${k.lip} degree lip (${k.lipLength} m straight) ${lipHeight(RAMPS_SLOPE).toFixed(2)} m above the slope's line, a ${k.table} m table at the slope's angle, a knuckle of R ${k.knuckle} m, a ${k.landingLength} m landing at ${k.landing} degrees and R ${k.outrun} m back to the slope, so each drops the run some 7 m below the line of its approach. Chosen where the sources are silent, from a point-mass flight with the glide's drag: riders reaching the kicker at 10-14 m/s land on the landing with the speed across it of a drop of at most 1.4 m (an equivalent fall height), slower ones on the table; the lip's radius keeps the load on the transition at 2-2.4 g for 11-13 m/s. ${COMMON_DESCRIPTION}`,
    path,
  };
}

// --- 3. Drop-off --------------------------------------------------------------------------------

/** 6 degrees for 300 m: a shallow approach of about half a minute [U]. */
export const DROP_APPROACH_SLOPE = 6;
const DROP_APPROACH = 300;
/** The drop: the approach ends at a sharp lip over a 60 degree face 2.5 m long, then a concave foot
 *  of R 3 m onto a 30 m landing at 28 degrees: the lip stands 3.36 m above the top of the landing
 *  (the middle of 2-4 m). Riders leaving the lip at 8-16 m/s land 8-25 m beyond it, on the landing, with the
 *  speed across it of a drop of 2-3.2 m (a point-mass flight with the glide's drag) [D]; the sizes
 *  are chosen where the sources are silent [U]. */
const DROP = { face: 60, faceLength: 2.5, foot: 3, landing: 28, landingLength: 30 };
/** The steeper slope: 15 degrees for 200 m, near a half-pipe's pitch (16-17 degrees, notes 3.1 [V])
 *  and within the slopes where carving is possible (notes 4.3); a glider nears 20 m/s on it. Then
 *  R 80 m down to a 5 degree slope of 250 m that slows the rider again before the run-out [U]. */
export const DROP_STEEP_SLOPE = 15;
const DROP_STEEP = 200;
const DROP_AFTER_SLOPE = 5, DROP_AFTER = 250;

function dropoff(): Built {
  const d = DROP;
  const path: Segment[] = [
    ...startSegments(DROP_APPROACH_SLOPE),
    { length: DROP_APPROACH, slope: -DROP_APPROACH_SLOPE },
    { length: d.faceLength, slope: -d.face },
    { radius: d.foot, to: -d.landing },
    { length: d.landingLength, slope: -d.landing },
    { radius: 50, to: -DROP_STEEP_SLOPE },
    { length: DROP_STEEP, slope: -DROP_STEEP_SLOPE },
    { radius: 80, to: -DROP_AFTER_SLOPE },
    { length: DROP_AFTER, slope: -DROP_AFTER_SLOPE },
    ...endSegments(),
  ];
  const height = d.faceLength * Math.sin(d.face * DEG) + d.foot * (Math.sin(d.face * DEG) - Math.sin(d.landing * DEG));
  return {
    id: 'ride-dropoff',
    name: 'Ride: drop-off',
    description: `A shallow slope leading to a drop-off into a steeper slope (the paper's section 4.3, Figure 10), bounded left and right by quarter-pipes. The run: ${DROP_APPROACH} m at ${DROP_APPROACH_SLOPE} degrees, then the drop across the whole run: a sharp lip over a ${d.face} degree face ${d.faceLength} m long and a concave foot of R ${d.foot} m onto a ${d.landingLength} m landing at ${d.landing} degrees, the lip ${height.toFixed(2)} m above the top of the landing; riders leaving the lip at 8-16 m/s land 8-25 m beyond it, with the speed across it of a drop of 2-3.2 m (an equivalent fall height from a point-mass flight with the glide's drag); R 50 m into the steeper slope, ${DROP_STEEP} m at ${DROP_STEEP_SLOPE} degrees (near a half-pipe's 16-17 degrees), then R 80 m down to ${DROP_AFTER} m at ${DROP_AFTER_SLOPE} degrees that slows the rider before the run-out. Chosen where the sources are silent: the drop of some 3 m (the middle of 2-4 m), the face, the landing and every length. ${COMMON_DESCRIPTION}`,
    path,
  };
}

export function buildScenes(): Record<string, string> {
  const out: Record<string, string> = {};
  for (const b of [flags(), ramps(), dropoff()]) out[`public/models/scenes/${b.id}.json`] = JSON.stringify(sceneFile(b), null, 1) + '\n';
  return out;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const root = fileURLToPath(new URL('../', import.meta.url));
  for (const [file, text] of Object.entries(buildScenes())) {
    writeFileSync(root + file, text);
    console.log(`wrote ${file}`);
  }
}
