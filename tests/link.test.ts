// The share-link codec's inflater: bytes counted as they stream out, so the size cap is shown to
// stop a deflate bomb while it inflates, not after.
import { deflateSync, strToU8 } from 'fflate';
import { describe, expect, it } from 'vitest';
import { INFLATE_SLICE, inflateCapped, motionFromLink, motionToLink } from '../web/src/model/link';
import { MAX_MOTION_BYTES, serializeMotion } from '../web/src/model/motion';
import { loadMotion, PRESET_DIVE } from './helpers';

/** Deflate turns one input byte into at most this many output bytes (RFC 1951 length codes). */
const MAX_EXPANSION = 1032;

describe('the link inflater', () => {
  it('stops a deflate bomb within one slice of the cap, while it streams', () => {
    const bomb = deflateSync(new Uint8Array(50_000_000), { level: 9 });
    expect(bomb.length).toBeLessThan(MAX_MOTION_BYTES); // small enough to pass the fragment check
    let delivered = 0;
    expect(() => inflateCapped(bomb, MAX_MOTION_BYTES, (n) => (delivered += n))).toThrow(/unpacks to more than 256 KiB/);
    expect(delivered).toBeGreaterThan(MAX_MOTION_BYTES);
    expect(delivered).toBeLessThanOrEqual(MAX_MOTION_BYTES + INFLATE_SLICE * MAX_EXPANSION);
  });

  it('delivers a real motion whole, byte for byte', () => {
    const text = JSON.stringify(loadMotion(PRESET_DIVE));
    let delivered = 0;
    const out = inflateCapped(deflateSync(strToU8(text), { level: 9 }), MAX_MOTION_BYTES, (n) => (delivered += n));
    expect(delivered).toBe(strToU8(text).length);
    expect(new TextDecoder().decode(out)).toBe(text);
  });

  it('takes exactly the cap, and refuses one byte more', () => {
    const atCap = deflateSync(new Uint8Array(MAX_MOTION_BYTES));
    expect(inflateCapped(atCap, MAX_MOTION_BYTES).length).toBe(MAX_MOTION_BYTES);
    expect(() => inflateCapped(deflateSync(new Uint8Array(MAX_MOTION_BYTES + 1)), MAX_MOTION_BYTES)).toThrow(/more than 256 KiB/);
  });

  it('says a truncated stream is damaged', () => {
    const packed = deflateSync(strToU8(JSON.stringify(loadMotion(PRESET_DIVE))));
    expect(() => inflateCapped(packed.subarray(0, packed.length - 8), MAX_MOTION_BYTES)).toThrow(/damaged/);
  });

  it('round-trips a preset through a link', () => {
    const motion = loadMotion(PRESET_DIVE);
    expect(motionFromLink(motionToLink(motion, 'https://example.org/airtime/'))).toEqual(motion);
  });

  it('carries exactly the deflated motion, base64url without padding', () => {
    const motion = loadMotion(PRESET_DIVE);
    const data = motionToLink(motion, 'https://example.org/').split('#motion=')[1];
    expect(data).toMatch(/^[A-Za-z0-9_-]+$/);
    // Decoded independently (Node's Buffer), the link's bytes are the deflated JSON, no more, no less.
    const bytes = Buffer.from(data, 'base64url');
    const json = JSON.stringify(JSON.parse(serializeMotion(motion))); // the link's compact form
    expect(new TextDecoder().decode(inflateCapped(new Uint8Array(bytes), MAX_MOTION_BYTES))).toBe(json);
    expect([...bytes]).toEqual([...deflateSync(strToU8(json), { level: 9 })]);
    expect(Buffer.from(bytes).toString('base64url')).toBe(data);
  });
});
