#version 330 core
// Lit part surfaces: a headlight slightly above and left of the eye (so the three faces of a
// box seen in the isometric view differ), a weak fill from the lower right so that faces away
// from the key light keep some shape, ambient, a faint highlight; tinted by state.
in vec3 v_viewPosition;
in vec3 v_viewNormal;
in vec4 v_colour;
flat in uint v_part;
flat in uint v_state;

uniform bool u_orthographic;
uniform float u_alpha;

out vec4 o_colour;

const uint kSelected = 1u;
const uint kHovered = 2u;
const uint kHighlighted = 4u;
// Selection orange and highlight green stand out against the usual blue, grey and brass parts.
const vec3 kSelectionTint = vec3(1.00, 0.36, 0.02);
const vec3 kHighlightTint = vec3(0.10, 0.80, 0.30);
const vec3 kKeyLight = vec3(-0.32, 0.48, 0.82);
const vec3 kFillLight = vec3(0.55, -0.35, 0.75);

void main()
{
    vec3 normal = normalize(v_viewNormal);
    if (!gl_FrontFacing)
        normal = -normal;  // open shells and inner faces are lit from the side they are seen
    vec3 toEye = u_orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-v_viewPosition);

    vec3 base = v_colour.rgb;
    if ((v_state & kSelected) != 0u)
        base = mix(base, kSelectionTint, 0.55);
    else if ((v_state & kHighlighted) != 0u)
        base = mix(base, kHighlightTint, 0.55);
    if ((v_state & kHovered) != 0u)
        base = mix(base, vec3(1.0), 0.35);  // lighter, so it reads apart from the selection

    vec3 key = normalize(kKeyLight);
    float diffuse = 0.68 * max(dot(normal, key), 0.0) + 0.18 * max(dot(normal, normalize(kFillLight)), 0.0);
    float specular = pow(max(dot(normal, normalize(key + toEye)), 0.0), 40.0);
    vec3 linear = base * (0.22 + diffuse) + vec3(0.12 * specular);
    // Colours are linear; the framebuffer is not sRGB, so encode here.
    o_colour = vec4(pow(clamp(linear, 0.0, 1.0), vec3(1.0 / 2.2)), v_colour.a * u_alpha);
}
