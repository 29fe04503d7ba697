#include "gray.h"

#include <stddef.h>

void
mcvt_gray_cells (const float *rgb, int width, int height, int cell, float *out)
{
  int rows = height / cell, cols = width / cell;
  float scale = 1.f / (255.f * cell * cell);

  for (int r = 0; r < rows; r++) {
    for (int c = 0; c < cols; c++) {
      float sum = 0.f;
      for (int y = r * cell; y < (r + 1) * cell; y++) {
        const float *px = rgb + ((size_t) y * width + c * cell) * 3;
        for (int x = 0; x < cell; x++, px += 3)
          sum += 0.299f * px[0] + 0.587f * px[1] + 0.114f * px[2];
      }
      out[r * cols + c] = sum * scale - 0.5f;
    }
  }
}
