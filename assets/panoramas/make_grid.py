#!/usr/bin/env python3
"""Makes grid.png, the calibration panorama (assets/panoramas/README.md): an equirectangular
2048 x 1024 image with lines every 15 degrees of longitude and latitude (thicker every 90),
the axis directions labelled where renderlab's convention puts them (docs/panoramas.md:
the centre is -Z, u grows toward +X, the top row is +Y, the seam u = 0 / 1 is +Z), and each
octant tinted, so a wrong u, v, seam or pole shows at a glance.

    /usr/bin/python3 assets/panoramas/make_grid.py assets/panoramas/grid.png
"""
import sys

from PIL import Image, ImageDraw, ImageFont

W, H = 2048, 1024
image = Image.new("RGB", (W, H))
draw = ImageDraw.Draw(image)
# Octant tints: x sign from u (u > 0.5: +X), y from v (top half +Y), z from u (middle half -Z).
for j in range(H):
    for i in range(W):
        u, v = (i + 0.5) / W, (j + 0.5) / H
        x_pos = u > 0.5
        y_pos = v < 0.5
        z_neg = 0.25 < u < 0.75
        r = 150 if x_pos else 70
        g = 150 if y_pos else 70
        b = 150 if z_neg else 70
        image.putpixel((i, j), (r, g, b))
for k in range(0, 360, 15):
    x = round(k / 360 * W)
    draw.line([(x, 0), (x, H)], fill=(255, 255, 255) if k % 90 == 0 else (210, 210, 210), width=5 if k % 90 == 0 else 1)
for k in range(15, 180, 15):
    y = round(k / 180 * H)
    draw.line([(0, y), (W, y)], fill=(255, 255, 255) if k == 90 else (210, 210, 210), width=5 if k == 90 else 1)
try:
    font = ImageFont.truetype("DejaVuSans-Bold.ttf", 48)
except OSError:
    font = ImageFont.load_default()
labels = [("-Z", 0.5, 0.5), ("+X", 0.75, 0.5), ("-X", 0.25, 0.5), ("+Z", 0.0, 0.5), ("+Z", 1.0, 0.5),
          ("+Y", 0.5, 0.04), ("-Y", 0.5, 0.96)]
for text, u, v in labels:
    x, y = u * W, v * H
    box = draw.textbbox((0, 0), text, font=font)
    w, h = box[2] - box[0], box[3] - box[1]
    x = min(max(x - w / 2, 4), W - w - 4)
    draw.rectangle([x - 6, y - h / 2 - 8, x + w + 6, y + h / 2 + 8], fill=(20, 20, 20))
    draw.text((x, y - h / 2 - box[1]), text, font=font, fill=(255, 230, 60))
image.save(sys.argv[1] if len(sys.argv) > 1 else "grid.png", optimize=True)
