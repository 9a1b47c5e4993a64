package org.tafbm.bench.internal;

import java.awt.AlphaComposite;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.AffineTransform;
import java.awt.image.BufferedImage;
import org.locationtech.jts.awt.ShapeWriter;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;

/**
 * One map request's drawing surface: a transparent image covering a map extent at a scale denominator, into which
 * polygons are drawn as a WMS GetMap draws a polygon symbolizer with GeoServer's default polygon style (fill
 * {@code #AAAAAA}, 1 px {@code #000000} outline, antialiasing on): {@link Graphics2D#fill} then
 * {@link Graphics2D#draw} of each geometry's shape.
 *
 * <p>The pixel is OGC's standardized rendering pixel, 0.28 mm × 0.28 mm (OGC Symbology Encoding 1.1, 05-077r4,
 * §10.2, and the WMS 1.3 scale denominator definition: pixel size = 0.00028 m × scale denominator), so a map unit
 * of one metre (EPSG:3067) is {@code 1 / (0.00028 × scale)} pixels. The image covers the extent plus one pixel on
 * every side (room for the half-pixel outline and its antialiasing), north up: {@code x → (x − minX) / p + 1},
 * {@code y → (maxY − y) / p + 1} with {@code p} the pixel size in metres.
 *
 * <p>Like a GetMap request (GeoServer's {@code ImageUtils.createImage} for a transparent PNG, then
 * {@code prepareTransparency}), {@link #open} allocates a new {@link BufferedImage#TYPE_4BYTE_ABGR} image and clears
 * it to transparent with antialiasing off; only then is antialiasing switched on for the features.
 *
 * <p>The JTS-to-Java2D conversion is JTS's {@link ShapeWriter}: per polygon a {@code GeneralPath} per ring, holes
 * appended to the shell's path (even-odd rule), every vertex kept passed through a {@code PointTransformation} and
 * then stored as a {@code float} (jts-core 1.20, {@code ShapeWriter.appendRing} and {@code PolygonShape.addToRing}).
 * The metre-to-pixel transform is that point transformation, applied in {@code double} before the cast, not the
 * {@code Graphics2D} transform: a {@code float} of an EPSG:3067 northing (~6.67e6 m) is only good to 0.5 m, a sixth
 * of a pixel at 1:10,000, while a {@code float} pixel coordinate is exact to far below a pixel. Vertices are thinned
 * as GeoTools' {@code StreamingRenderer} thins them before drawing: its maximum displacement for generalization
 * during rendering is 0.8 px ({@code generalizationDistance = 0.8}, applied by its {@code Decimator} per axis in map
 * units), here {@link ShapeWriter#setDecimation} with {@value #DECIMATION_PIXELS} px in metres (the same per-axis
 * test against the last vertex kept).
 *
 * <p>Limits: an approximation of a real renderer's work per feature, not GeoServer's own: no labels, no
 * reprojection, no style evaluation or rule filtering, no screen map, no PNG encoding; GeoTools' renderer
 * ({@code StreamingRenderer}) is not in the geotools-wrapper bundle the project builds against. Not thread-safe: one
 * canvas per request and thread, as a request's own image is.
 */
public final class MapCanvas {
    /** OGC's standardized rendering pixel size in metres (0.28 mm). */
    public static final double PIXEL_METRES = 0.00028;
    /**
     * Most pixels accepted (a 64 MiB image, 32 × a full-screen map): beyond it a request is refused rather than
     * allowed to take the benchmark's heap.
     */
    public static final long MAX_PIXELS = 16L << 20;
    /** StreamingRenderer's default generalization distance in pixels (vertices closer on both axes are skipped). */
    public static final double DECIMATION_PIXELS = 0.8;
    /** GeoServer's default polygon style: fill grey {@code #AAAAAA}. */
    public static final Color FILL = new Color(0xAA, 0xAA, 0xAA);
    /** GeoServer's default polygon style: outline black {@code #000000}, 1 px wide. */
    public static final Color STROKE = Color.BLACK;

    private final BufferedImage image;
    private final Graphics2D graphics;
    private final ShapeWriter writer;
    private final AffineTransform toPixels;
    private long vertices;
    private int shapes;

    private MapCanvas(BufferedImage image, AffineTransform toPixels, double pixel) {
        this.image = image;
        this.toPixels = toPixels;
        // the point transformation of ShapeWriter: metres to pixels in double, then ShapeWriter casts to float
        double sx = toPixels.getScaleX();
        double sy = toPixels.getScaleY();
        double tx = toPixels.getTranslateX();
        double ty = toPixels.getTranslateY();
        this.writer = new ShapeWriter((src, dest) -> dest.setLocation(sx * src.x + tx, sy * src.y + ty));
        writer.setDecimation(DECIMATION_PIXELS * pixel); // in map units, as ShapeWriter compares its input
        Graphics2D g = image.createGraphics();
        // the background as GeoServer clears a transparent map: antialiasing off, SRC composite, alpha 0
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_OFF);
        g.setComposite(AlphaComposite.Src);
        g.setColor(new Color(0, 0, 0, 0));
        g.fillRect(0, 0, image.getWidth(), image.getHeight());
        g.setComposite(AlphaComposite.SrcOver);
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setStroke(new BasicStroke(1f));
        this.graphics = g;
    }

    /**
     * A new request's canvas: an image covering {@code extent} at 1:{@code scaleDenominator}, cleared.
     *
     * @param extent the map extent in metres (EPSG:3067 or any projected CRS in metres); not mutated
     * @param scaleDenominator the request's scale denominator
     * @return the canvas; {@link #dispose} it when the request is drawn
     * @throws IllegalArgumentException if the extent is null, empty or not finite, the scale is not a positive
     *     finite number, or the image would have more than {@value #MAX_PIXELS} pixels
     */
    public static MapCanvas open(Envelope extent, double scaleDenominator) {
        if (extent == null || extent.isNull() || !Double.isFinite(extent.getMinX())
                || !Double.isFinite(extent.getMaxX()) || !Double.isFinite(extent.getMinY())
                || !Double.isFinite(extent.getMaxY())) {
            throw new IllegalArgumentException("the extent must be a non-empty finite envelope, not " + extent);
        }
        if (!(scaleDenominator > 0) || !Double.isFinite(scaleDenominator)) {
            throw new IllegalArgumentException("the scale denominator must be positive and finite, not "
                    + scaleDenominator);
        }
        double p = pixelSize(scaleDenominator);
        long w = side(extent.getWidth(), p);
        long h = side(extent.getHeight(), p);
        if (!(w <= MAX_PIXELS && h <= MAX_PIXELS && w * h <= MAX_PIXELS)) {
            throw new IllegalArgumentException("a " + w + " × " + h + " px image for " + extent + " at 1:"
                    + scaleDenominator + " exceeds " + MAX_PIXELS + " pixels");
        }
        AffineTransform t = new AffineTransform(1 / p, 0, 0, -1 / p, 1 - extent.getMinX() / p,
                1 + extent.getMaxY() / p);
        return new MapCanvas(new BufferedImage((int) w, (int) h, BufferedImage.TYPE_4BYTE_ABGR), t, p);
    }

    /** The ground size of one pixel in metres at 1:{@code scaleDenominator}: 0.00028 m × the denominator. */
    public static double pixelSize(double scaleDenominator) {
        return PIXEL_METRES * scaleDenominator;
    }

    /** Pixels for a ground length: the length in pixels rounded up, plus one pixel of margin on each side. */
    private static long side(double metres, double pixel) {
        return (long) Math.ceil(metres / pixel) + 2;
    }

    /**
     * Draws one geometry: filled, then outlined. A null or empty geometry draws nothing (a feature without
     * geometry is skipped, as a renderer skips it).
     *
     * @param g the geometry in the extent's CRS; not mutated
     */
    public void draw(Geometry g) {
        if (g == null || g.isEmpty()) {
            return;
        }
        Shape s = writer.toShape(g);
        graphics.setColor(FILL);
        graphics.fill(s);
        graphics.setColor(STROKE);
        graphics.draw(s);
        vertices += g.getNumPoints();
        shapes++;
    }

    /** Releases the Graphics2D; the image stays readable. */
    public void dispose() {
        graphics.dispose();
    }

    /** The image drawn so far (the canvas's own, not a copy). */
    public BufferedImage image() {
        return image;
    }

    /** A copy of the metre-to-pixel transform (pixel centres at half-integer coordinates, Java2D's convention). */
    public AffineTransform toPixels() {
        return new AffineTransform(toPixels);
    }

    /** Vertices of the geometries drawn so far. */
    public long vertices() {
        return vertices;
    }

    /** Geometries drawn so far (null and empty ones not counted). */
    public int shapes() {
        return shapes;
    }

    /**
     * A value derived from what was drawn, so a benchmark's work is not dead code: the vertices drawn and the
     * ARGB value of the image's centre pixel.
     */
    public long checksum() {
        return vertices * 31 + image.getRGB(image.getWidth() / 2, image.getHeight() / 2);
    }
}
