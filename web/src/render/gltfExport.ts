// A take as a glTF 2.0 animation of its rigid links, through three.js's GLTFExporter: one node per
// body drawn as its collision shape in its look's colour, and one clip with each body's position
// and orientation at every trajectory frame. Blender and the three.js editor open it as it is.
import { AnimationClip, Group, Mesh, MeshStandardMaterial, QuaternionKeyframeTrack, VectorKeyframeTrack } from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import type { TrajectoryDoc } from '../exports/trajectory';
import type { CharacterDef } from '../model/character';
import { shapeGeometry } from './Figure';

/** The .gltf file's text (JSON, its buffers embedded). */
export async function takeGltf(character: CharacterDef, doc: TrajectoryDoc, name: string): Promise<string> {
  const root = new Group();
  root.name = name;
  const first = doc.frames[0];
  character.bodies.forEach((b, i) => {
    const mesh = new Mesh(shapeGeometry(b), new MeshStandardMaterial({ color: b.look?.color ?? '#9aa4ad', roughness: 0.6 }));
    mesh.name = b.name;
    const s = first.bodies[i];
    mesh.position.set(s[0], s[1], s[2]);
    mesh.quaternion.set(s[3], s[4], s[5], s[6]);
    root.add(mesh);
  });
  const times = Float32Array.from(doc.frames, (f) => f.t - first.t);
  const tracks = character.bodies.flatMap((b, i) => [
    new VectorKeyframeTrack(`${b.name}.position`, times, doc.frames.flatMap((f) => f.bodies[i].slice(0, 3))),
    new QuaternionKeyframeTrack(`${b.name}.quaternion`, times, doc.frames.flatMap((f) => f.bodies[i].slice(3, 7))),
  ]);
  const clip = new AnimationClip(name, times[times.length - 1], tracks);
  const gltf = await new GLTFExporter().parseAsync(root, { animations: [clip], binary: false, onlyVisible: false });
  root.traverse((o) => {
    if (o instanceof Mesh) {
      o.geometry.dispose();
      (o.material as MeshStandardMaterial).dispose();
    }
  });
  return JSON.stringify(gltf);
}
