#version 330 core
// The id buffer for picking: part index + 1, 0 is the background.
flat in uint v_part;

out uint o_part;

void main()
{
    o_part = v_part + 1u;
}
