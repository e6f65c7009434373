// A recorded run as judges and analyses read it: poses and contacts by step, from the page's Take or
// from runMotion's trajectory (sports/record.ts makes one of each). Sport-neutral, so the sim layer
// can hand its recordings up without knowing who reads them.
export interface RunRecord {
  dt: number;
  /** Steps recorded: poses exist for the steps the record samples, contacts for 1..steps. */
  steps: number;
  bodyCount: number;
  /** The pose after `step` steps: per body, position then quaternion, `stride` numbers apart. */
  pose(step: number): ArrayLike<number>;
  stride: number;
  /** The bodies that touched the surroundings in step `step` (the step ending there), body i as bit i. */
  touching(step: number): number;
}
