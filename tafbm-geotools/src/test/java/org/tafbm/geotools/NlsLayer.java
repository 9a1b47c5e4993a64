package org.tafbm.geotools;

import java.awt.Rectangle;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.xml.parsers.DocumentBuilderFactory;
import org.geotools.api.data.Query;
import org.geotools.api.data.SimpleFeatureSource;
import org.geotools.api.feature.simple.SimpleFeature;
import org.geotools.api.feature.simple.SimpleFeatureType;
import org.geotools.api.filter.FilterFactory;
import org.geotools.api.filter.expression.Expression;
import org.geotools.api.referencing.crs.CoordinateReferenceSystem;
import org.geotools.coverage.grid.GridEnvelope2D;
import org.geotools.coverage.grid.GridGeometry2D;
import org.geotools.data.DataUtilities;
import org.geotools.data.memory.MemoryDataStore;
import org.geotools.data.simple.SimpleFeatureCollection;
import org.geotools.data.simple.SimpleFeatureIterator;
import org.geotools.factory.CommonFactoryFinder;
import org.geotools.feature.simple.SimpleFeatureBuilder;
import org.geotools.feature.simple.SimpleFeatureTypeBuilder;
import org.geotools.filter.ExpressionDOMParser;
import org.geotools.filter.function.EnvFunction;
import org.geotools.filter.function.RenderingTransformation;
import org.geotools.geometry.jts.ReferencedEnvelope;
import org.geotools.referencing.CRS;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.io.ParseException;
import org.locationtech.jts.io.WKTReader;
import org.tafbm.io.PairsCsv;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.Node;
import org.w3c.dom.NodeList;

/**
 * Test fixture: the bundled NLS Helsinki pairs (data/nls-helsinki/pairs-50k.csv, EPSG:3067, on the test class
 * path as /nls-helsinki/pairs-50k.csv) as one layer with two geometry attributes, the way a database view joining
 * the detailed and the generalized table presents them: {@code geom} (a, the default geometry), {@code geom_50k}
 * (b), {@code nls_id}, {@code iou}. Feature ids are {@code buildings.<id>}.
 *
 * <p>{@link #render} replays what GeoServer does with an SLD transformation, from GeoTools 33.1's sources (no
 * GeoServer runs here, and gt-xml / gt-render are not in the geotools-wrapper):
 * <ol>
 *   <li>{@code SLDParser} (gt-xml, lines 862-865) parses the single child of {@code <Transformation>} with
 *       {@code new ExpressionDOMParser(CommonFactoryFinder.getFilterFactory(null)).expression(node)} from a
 *       namespace-aware DOM: {@link #transformation};</li>
 *   <li>GeoServer's {@code RenderingVariablesCallback} sets {@code wms_scale_denominator} with
 *       {@code EnvFunction.setLocalValue};</li>
 *   <li>{@code StreamingRenderer.getStyleQuery} builds the rendering query: a BBOX on the style's geometry
 *       attribute (the default geometry) and the style's attributes as properties;</li>
 *   <li>{@code RenderingTransformationHelper.applyRenderingTransformation} (gt-render, lines 121-147) calls
 *       {@code tx.invertQuery(renderingQuery, gridGeometry)}, {@code DataUtilities.mixQueries(layerQuery,
 *       optimizedQuery, null)}, {@code featureSource.getFeatures(mixedQuery)} and
 *       {@code transformation.evaluate(features)}.</li>
 * </ol>
 */
final class NlsLayer {
    static final String TYPE = "buildings";
    static final String A = "geom";
    static final String B = "geom_50k";
    static final FilterFactory FF = CommonFactoryFinder.getFilterFactory(null);

    record Pair(String id, Polygon a, Polygon b, double iou) {
        String fid() {
            return TYPE + "." + id;
        }
    }

    private static List<Pair> pairs;

    private NlsLayer() {
    }

    /** The 574 pairs, in file order. */
    static synchronized List<Pair> pairs() {
        if (pairs == null) {
            WKTReader r = new WKTReader();
            List<Pair> out = new ArrayList<>();
            for (PairsCsv.Row row : PairsCsv.readResource(NlsLayer.class, "/nls-helsinki/pairs-50k.csv")) {
                try {
                    out.add(new Pair(row.id(), (Polygon) r.read(row.wktDetailed()),
                            (Polygon) r.read(row.wktGeneralized()), Double.parseDouble(row.columns().get("iou"))));
                } catch (ParseException e) {
                    throw new IllegalStateException(row.line() + ": " + e.getMessage(), e);
                }
            }
            pairs = List.copyOf(out);
        }
        return pairs;
    }

    static CoordinateReferenceSystem epsg(String code, boolean longitudeFirst) {
        try {
            return CRS.decode(code, longitudeFirst);
        } catch (Exception e) {
            throw new IllegalStateException(e);
        }
    }

    static SimpleFeatureType type(CoordinateReferenceSystem crs, Class<?> binding, boolean withGeneralized) {
        SimpleFeatureTypeBuilder tb = new SimpleFeatureTypeBuilder();
        tb.setName(TYPE);
        tb.setCRS(crs);
        tb.add(A, binding);
        if (withGeneralized) {
            tb.add(B, binding);
        }
        tb.add("nls_id", String.class);
        tb.add("iou", Double.class);
        tb.setDefaultGeometry(A);
        return tb.buildFeatureType();
    }

    static SimpleFeature feature(SimpleFeatureType type, String fid, Geometry a, Geometry b, String id, double iou) {
        SimpleFeatureBuilder fb = new SimpleFeatureBuilder(type);
        fb.set(A, a);
        if (type.getDescriptor(B) != null) {
            fb.set(B, b);
        }
        fb.set("nls_id", id);
        fb.set("iou", iou);
        return fb.buildFeature(fid);
    }

    /** The NLS pairs as a MemoryDataStore layer in EPSG:3067. */
    static MemoryDataStore store() {
        SimpleFeatureType type = type(epsg("EPSG:3067", false), Polygon.class, true);
        MemoryDataStore store = new MemoryDataStore(type);
        for (Pair p : pairs()) {
            store.addFeature(feature(type, p.fid(), p.a(), p.b(), p.id(), p.iou()));
        }
        return store;
    }

    static SimpleFeatureSource source(MemoryDataStore store) {
        try {
            return store.getFeatureSource(TYPE);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The extent of all a and b. */
    static Envelope extent() {
        Envelope e = new Envelope();
        for (Pair p : pairs()) {
            e.expandToInclude(p.a().getEnvelopeInternal());
            e.expandToInclude(p.b().getEnvelopeInternal());
        }
        return e;
    }

    /** Parses the transformation of an SLD file on the test class path as SLDParser does. */
    static Expression transformation(String resource) {
        try (InputStream in = NlsLayer.class.getResourceAsStream(resource)) {
            if (in == null) {
                throw new IllegalStateException(resource + " not on the test class path");
            }
            DocumentBuilderFactory dbf = DocumentBuilderFactory.newInstance();
            dbf.setNamespaceAware(true); // as SLDParser.newDocumentBuilder(true)
            Document dom = dbf.newDocumentBuilder().parse(in);
            NodeList tx = dom.getElementsByTagNameNS("*", "Transformation");
            if (tx.getLength() != 1) {
                throw new IllegalStateException(resource + ": " + tx.getLength() + " Transformation elements");
            }
            Node child = tx.item(0).getFirstChild();
            while (child != null && child.getNodeType() != Node.ELEMENT_NODE) {
                child = child.getNextSibling();
            }
            if (!(child instanceof Element)) {
                throw new IllegalStateException(resource + ": empty Transformation");
            }
            return new ExpressionDOMParser(CommonFactoryFinder.getFilterFactory(null)).expression(child);
        } catch (Exception e) {
            throw new IllegalStateException(resource + ": " + e, e);
        }
    }

    /** A grid of the size GeoServer would use to show {@code view} at {@code scale} (0.28 mm pixels). */
    static GridGeometry2D grid(ReferencedEnvelope view, double scale) {
        int w = Math.max(1, (int) Math.round(view.getWidth() / (scale * 0.00028)));
        int h = Math.max(1, (int) Math.round(view.getHeight() / (scale * 0.00028)));
        return new GridGeometry2D(new GridEnvelope2D(new Rectangle(0, 0, w, h)), view);
    }

    /**
     * The rendering query StreamingRenderer.getStyleQuery builds for a style drawing the default geometry and
     * using nls_id and iou (say, as label and colour): a BBOX on the default geometry and exactly the style's
     * attributes as properties, so geom_50k is not among them.
     */
    static Query renderingQuery(ReferencedEnvelope view) {
        return new Query(TYPE, FF.bbox(FF.property(A), view),
                List.of(FF.property(A), FF.property("nls_id"), FF.property("iou")));
    }

    /**
     * Runs the transformation as gt-render runs it (see the class doc) with {@code wms_scale_denominator} set to
     * {@code scale} on this thread (and removed afterwards); returns the output geometries by feature id.
     */
    static Map<String, SimpleFeature> render(Expression transformation, SimpleFeatureSource source,
            ReferencedEnvelope view, Object scale) {
        EnvFunction.setLocalValue("wms_scale_denominator", scale);
        try {
            RenderingTransformation tx = (RenderingTransformation) transformation;
            double s = scale instanceof Number n ? n.doubleValue() : Double.parseDouble(scale.toString());
            Query optimized = tx.invertQuery(renderingQuery(view), grid(view, s));
            // the layer query GeoServer passes when the layer has no definition query: all properties, no filter
            Query mixed = DataUtilities.mixQueries(new Query(TYPE), optimized, null);
            SimpleFeatureCollection input = source.getFeatures(mixed);
            SimpleFeatureCollection output = (SimpleFeatureCollection) tx.evaluate(input);
            Map<String, SimpleFeature> out = new LinkedHashMap<>();
            try (SimpleFeatureIterator it = output.features()) {
                while (it.hasNext()) {
                    SimpleFeature f = it.next();
                    out.put(f.getID(), f);
                }
            }
            return out;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } finally {
            EnvFunction.removeLocalValue("wms_scale_denominator");
        }
    }

    static ReferencedEnvelope view(Envelope e, CoordinateReferenceSystem crs) {
        return new ReferencedEnvelope(e, crs);
    }
}
