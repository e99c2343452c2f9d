import { Color, ShaderMaterial, Vector3 } from 'three';

const VERTEX = /* glsl */`
uniform vec3 lightDirection;
uniform vec3 lightColor;
uniform vec3 ambientColor;
varying vec3 vColor;
vec3 toSrgb(vec3 c) {
  return mix(pow(c, vec3(0.41666)) * 1.055 - vec3(0.055), c * 12.92, vec3(lessThanEqual(c, vec3(0.0031308))));
}
void main() {
  vec3 n = normalize(mat3(modelMatrix) * normal);
  float dotNL = max(dot(n, lightDirection), 0.0);
  vec3 lin = (ambientColor + dotNL * lightColor) * (0.31830988618 * color);   // three's BRDF_Lambert
  vColor = toSrgb(clamp(lin, 0.0, 1.0));
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;

const FRAGMENT = /* glsl */`
varying vec3 vColor;
void main() { gl_FragColor = vec4(vColor, 1.0); }`;

/**
 * Lambert shading evaluated per vertex (Gouraud), for software rasterisers: the same
 * arithmetic as three's MeshLambertMaterial — (ambient + max(n·l, 0)·sun)·color/π in linear
 * light, then the sRGB transfer — with the per-pixel work reduced to one interpolated colour.
 * One ambient and one directional light (world-space direction toward the light, fixed in
 * the scene); vertex colours from the `color` attribute. The model's mesh has no
 * non-uniform scale, so mat3(modelMatrix) carries normals.
 */
export class VertexLitMaterial extends ShaderMaterial {
  constructor(lightDirection: Vector3, lightColor: Color, ambientColor: Color) {
    super({
      vertexShader: VERTEX,
      fragmentShader: FRAGMENT,
      vertexColors: true,
      uniforms: {
        lightDirection: { value: lightDirection.clone().normalize() },
        lightColor: { value: new Vector3(lightColor.r, lightColor.g, lightColor.b) },
        ambientColor: { value: new Vector3(ambientColor.r, ambientColor.g, ambientColor.b) },
      },
    });
  }
}
