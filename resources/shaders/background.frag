#version 330 core
// A subtle vertical gradient behind the model (sRGB colours).
in float v_height;

uniform vec3 u_bottom;
uniform vec3 u_top;

out vec4 o_colour;

void main()
{
    o_colour = vec4(mix(u_bottom, u_top, clamp(v_height, 0.0, 1.0)), 1.0);
}
