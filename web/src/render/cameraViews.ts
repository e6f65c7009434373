// What the page needs to know about the 3D view before three.js has loaded (the view is a chunk of
// its own, loaded while the page paints): the camera presets and the error WebGL's absence raises.
export type CameraView = 'default' | 'side' | 'front' | 'top';
export const CAMERA_VIEWS: readonly CameraView[] = ['default', 'side', 'front', 'top'];

export class WebGLUnavailableError extends Error {
  override name = 'WebGLUnavailableError';
}
