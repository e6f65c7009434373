// Share links: the whole motion, deflated and base64url-encoded, in the URL fragment
// (`#motion=...`), so it never reaches a server. Decoding is defensive: a hand-edited, truncated
// or hostile link gets a message that says what is wrong, and inflation stops at the size cap.
import { Inflate, deflateSync, strToU8, strFromU8 } from 'fflate';
import { ModelError } from './check';
import { MAX_MOTION_BYTES, parseMotion, serializeMotion, type Motion } from './motion';
import { goalToParam, type Goal } from './goal';

export const LINK_KEY = 'motion';
const LINK_SOURCE = 'share link';
const MAX_FRAGMENT = 64 * 1024;

function toBase64Url(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i++) s += String.fromCharCode(bytes[i]);
  return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text: string): Uint8Array {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new ModelError(LINK_SOURCE, '', 'the motion data has characters a link cannot contain (was it cut or edited?)');
  const b64 = text.replace(/-/g, '+').replace(/_/g, '/') + '==='.slice((text.length + 3) % 4);
  let bin: string;
  try {
    bin = atob(b64);
  } catch {
    throw new ModelError(LINK_SOURCE, '', 'the motion data is not valid base64 (was the link cut short?)');
  }
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

/** Input bytes pushed into the inflater at a time: deflate expands a byte at most 1032-fold, so a
 *  slice never unpacks to more than about 66 KB before the cap is checked again. */
export const INFLATE_SLICE = 64;

/**
 * Inflates `packed`, stopping as soon as more than `cap` bytes have come out: the input streams in
 * small slices, so a deflate bomb never inflates past the cap plus one slice's output.
 * `onChunk` sees every output chunk's size as it streams.
 */
export function inflateCapped(packed: Uint8Array, cap: number, onChunk?: (size: number) => void): Uint8Array {
  const chunks: Uint8Array[] = [];
  let size = 0;
  const tooLarge = new ModelError(LINK_SOURCE, '', `the motion unpacks to more than ${cap / 1024} KiB: not an Airtime motion`);
  let ended = false;
  const inflater = new Inflate((chunk, final) => {
    onChunk?.(chunk.length);
    size += chunk.length;
    if (size > cap) throw tooLarge; // thrown inside the stream: inflation stops here
    chunks.push(chunk);
    if (final) ended = true;
  });
  try {
    for (let at = 0; at < packed.length; at += INFLATE_SLICE)
      inflater.push(packed.subarray(at, at + INFLATE_SLICE), at + INFLATE_SLICE >= packed.length);
    if (packed.length === 0) inflater.push(packed, true);
  } catch (e) {
    if (e === tooLarge) throw e;
    ended = false;
  }
  if (!ended) throw new ModelError(LINK_SOURCE, '', 'the motion data is damaged (it does not unpack): was the link cut short or edited?');
  const bytes = new Uint8Array(size);
  let at = 0;
  for (const c of chunks) {
    bytes.set(c, at);
    at += c.length;
  }
  return bytes;
}

/** The fragment (without '#') that carries a motion. */
export function motionToFragment(motion: Motion): string {
  const json = JSON.stringify(JSON.parse(serializeMotion(motion)));
  return `${LINK_KEY}=${toBase64Url(deflateSync(strToU8(json), { level: 9 }))}`;
}

/** A link holding the motion, and with a goal, a challenge (model/goal.ts). */
export function motionToLink(motion: Motion, base: string, goal?: Goal): string {
  return `${base.split('#')[0]}#${motionToFragment(motion)}${goal ? '&' + goalToParam(goal) : ''}`;
}

/** The motion in a link or fragment; undefined when it carries none; ModelError when it is broken. */
export function motionFromLink(link: string): Motion | undefined {
  const hash = link.includes('#') ? link.slice(link.indexOf('#') + 1) : link;
  if (hash.length > MAX_FRAGMENT) throw new ModelError(LINK_SOURCE, '', `the link is longer than ${MAX_FRAGMENT / 1024} KiB: not an Airtime motion link`);
  const params = new URLSearchParams(hash);
  const data = params.get(LINK_KEY);
  if (data === null) return undefined;
  if (data.length === 0) throw new ModelError(LINK_SOURCE, '', 'the link holds no motion data');
  const bytes = inflateCapped(fromBase64Url(data), MAX_MOTION_BYTES);
  let text: string;
  try {
    text = strFromU8(bytes);
  } catch {
    throw new ModelError(LINK_SOURCE, '', 'the motion data is not text');
  }
  return parseMotion(LINK_SOURCE, text);
}
