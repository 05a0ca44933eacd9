#version 330 core
// One vertex of a part instance: the geometry's local vertex placed by the instance's rigid
// transform. Shared by the fill, edge and id passes.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 i_axisX;
layout(location = 3) in vec3 i_axisY;
layout(location = 4) in vec3 i_axisZ;
layout(location = 5) in vec3 i_translation;
layout(location = 6) in vec4 i_colour;
layout(location = 7) in uint i_part;
layout(location = 8) in uint i_state;

uniform mat4 u_view;
uniform mat4 u_projection;
// The selection outline pass: > 0 pushes selected instances out along their normals by this
// many pixels (their back faces then show as a rim around the part); others are dropped.
uniform float u_outlinePixels;
uniform vec2 u_viewportPixels;

const uint kSelected = 1u;

out vec3 v_viewPosition;
out vec3 v_viewNormal;
out vec4 v_colour;
flat out uint v_part;
flat out uint v_state;

void main()
{
    mat3 rotation = mat3(i_axisX, i_axisY, i_axisZ);
    vec4 viewPosition = u_view * vec4(rotation * a_position + i_translation, 1.0);
    v_viewPosition = viewPosition.xyz;
    // Rigid transforms: the rotation maps normals as it maps directions.
    v_viewNormal = mat3(u_view) * (rotation * a_normal);
    v_colour = i_colour;
    v_part = i_part;
    v_state = i_state;
    gl_Position = u_projection * viewPosition;
    if (u_outlinePixels > 0.0) {
        if ((i_state & kSelected) == 0u) {
            gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume
            return;
        }
        vec2 direction = (u_projection * vec4(v_viewNormal, 0.0)).xy;
        if (dot(direction, direction) > 0.0)
            gl_Position.xy += normalize(direction) * u_outlinePixels * 2.0 / u_viewportPixels * gl_Position.w;
    }
}
