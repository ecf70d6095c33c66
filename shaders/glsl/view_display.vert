#version 450 core
// Viewer glue (GLSL only, apps/parallax/view_display.cpp): one triangle that covers the whole
// viewport, made from gl_VertexID alone, so the display needs no vertex buffer.
void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));  // 0,0 2,0 0,2
    gl_Position = vec4(corner * 2.0f - 1.0f, 0.0f, 1.0f);
}
