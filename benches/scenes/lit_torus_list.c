/*
 * lit_torus_list - lit_torus compiled once into a display list (the
 * glDrawElements from client arrays inside glNewList(GL_COMPILE)) and drawn
 * each frame by glCallList: a list of a mesh should cost about what the
 * glDrawElements of the same mesh costs.
 */
#define SCENE_NAME "lit_torus_list"
#define TORUS_LIST 1
#include "lit_torus.c"
