#version 410 core
// The look's colour. The ground: a ramp by its height (sand low, grass high) with faint contour
// lines, lit by Lambert's law from its own normal. The water over it, by its smoothed depth h_s:
//   - seen through: the ray refracted into the water (Snell, n = 1.33) crosses the optical path
//     d = h_s / cos(theta_t) down to the ground; Beer-Lambert's transmittance exp(-sigma d) per
//     colour (red absorbed most) fades the ground into the deep water's colour;
//   - reflected: the sky along the mirrored ray (horizon to zenith, and the sun's glint);
//   - blended by Fresnel's reflectance in Schlick's approximation,
//       F = F0 + (1 - F0) (1 - cos theta)^5,  F0 = ((n - 1) / (n + 1))^2 = 0.02 for water,
//     theta the angle between the view and the surface's normal: little reflection looking
//     straight down (the ground shows), most at grazing angles (the sky shows).
// The shore fades from water to ground as h_s falls to u_wet.
uniform vec3 u_eye;           // the camera, in the mesh's coordinates
uniform vec3 u_light;         // towards the sun, unit
uniform float u_absorption;   // sigma, per domain unit of path (green's; red absorbs more, blue less)
uniform float u_groundMin;
uniform float u_groundMax;
uniform float u_wet;          // the depth below which a cell shows its ground
in vec3 v_position;
in vec3 v_normal;
in vec3 v_groundNormal;
in float v_depth;
in float v_ground;
out vec4 color;

const float WATER_INDEX = 1.33;
const vec3 SKY_HORIZON = vec3(0.78, 0.85, 0.92);
const vec3 SKY_ZENITH = vec3(0.30, 0.50, 0.78);
const vec3 SUN = vec3(1.0, 0.95, 0.85);
const vec3 DEEP_WATER = vec3(0.03, 0.17, 0.27);      // what a path too long to see through shows
const vec3 ABSORPTION_SHARE = vec3(2.2, 1.0, 0.6);   // per colour, times u_absorption

// [listing look-colour]
float schlick(float cosTheta) {
    const float F0 = ((WATER_INDEX - 1.0) / (WATER_INDEX + 1.0)) * ((WATER_INDEX - 1.0) / (WATER_INDEX + 1.0));
    return F0 + (1.0 - F0) * pow(1.0 - clamp(cosTheta, 0.0, 1.0), 5.0);
}

vec3 sky(vec3 direction) {
    vec3 gradient = mix(SKY_HORIZON, SKY_ZENITH, clamp(direction.z, 0.0, 1.0));
    return gradient + 0.6 * SUN * pow(max(dot(direction, u_light), 0.0), 400.0);
}

vec3 groundColour() {
    float t = clamp((v_ground - u_groundMin) / max(u_groundMax - u_groundMin, 1e-6), 0.0, 1.0);
    vec3 base = mix(vec3(0.78, 0.70, 0.52), vec3(0.40, 0.52, 0.28), smoothstep(0.35, 0.9, t));
    // A contour line every 1/16 of the ground's range, half a line off its lowest level (flat
    // ground shows none), a pixel wide whatever the distance (fwidth).
    float level = (v_ground - u_groundMin) / max(u_groundMax - u_groundMin, 1e-6) * 16.0 + 0.5;
    float line = 1.0 - smoothstep(0.0, 1.5 * fwidth(level), abs(fract(level) - 0.5));
    base *= 1.0 - 0.08 * line * step(1e-6, u_groundMax - u_groundMin);
    return base * (0.35 + 0.65 * max(dot(normalize(v_groundNormal), u_light), 0.0));
}

void main() {
    vec3 bed = groundColour();
    vec3 n = normalize(v_normal);
    vec3 toEye = normalize(u_eye - v_position);
    float cosTheta = max(dot(n, toEye), 0.0);
    vec3 refracted = refract(-toEye, n, 1.0 / WATER_INDEX);
    float path = v_depth / max(-refracted.z, 0.05);
    vec3 transmitted = exp(-u_absorption * ABSORPTION_SHARE * path);
    vec3 through = bed * transmitted + DEEP_WATER * (1.0 - transmitted);
    vec3 reflected = sky(reflect(-toEye, n));
    vec3 water = mix(through, reflected, schlick(cosTheta));
    float wetness = smoothstep(u_wet, 4.0 * u_wet, v_depth);
    color = vec4(mix(bed, water, wetness), 1.0);
}
// [/listing]
