#version 330 core
// A triangle covering the viewport, generated from the vertex id (no vertex buffer).
out float v_height;

void main()
{
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    v_height = corner.y * 0.5;
    gl_Position = vec4(corner * 2.0 - 1.0, 1.0, 1.0);
}
