/* Ink (render/ink.py, its numpy twin): a marker's or felt pen's transparent dye, painted as a wash (watercolor.c,
 * wash_row, its parameters in the same places: the pooled rim, its width, grain, the felt's lines, the edge's
 * wobble) whose noises are a felt pen's: an edge that wanders by less than a watercolour's, and faint lines
 * along the stroke where a wash has a slow flow across it. */
#include "media.h"

void ink_init(medium_brush *br)
{
    media_table(br, 0, SALT_WOBBLE, 4.0, 1.5);
    media_table(br, 1, SALT_STREAK, 0.3, 9.0);
}
