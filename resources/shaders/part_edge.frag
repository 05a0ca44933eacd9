#version 330 core
// Feature edges (and the selection outline): a dark shade of the part's colour, the selection
// or highlight colour on selected and highlighted parts.
in vec3 v_viewPosition;
in vec3 v_viewNormal;
in vec4 v_colour;
flat in uint v_part;
flat in uint v_state;

uniform float u_alpha;

out vec4 o_colour;

const uint kSelected = 1u;
const uint kHovered = 2u;
const uint kHighlighted = 4u;
const vec3 kSelectionEdge = vec3(0.85, 0.16, 0.00);
const vec3 kHighlightEdge = vec3(0.00, 0.45, 0.10);

void main()
{
    vec3 edge = v_colour.rgb * 0.10;
    if ((v_state & kSelected) != 0u)
        edge = kSelectionEdge;
    else if ((v_state & kHighlighted) != 0u)
        edge = kHighlightEdge;
    else if ((v_state & kHovered) != 0u)
        edge = v_colour.rgb * 0.35;  // lighter, like the hovered surface
    o_colour = vec4(pow(edge, vec3(1.0 / 2.2)), v_colour.a * u_alpha);
}
