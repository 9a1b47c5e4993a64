package org.tafbm.geotools;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.HashMap;
import java.util.Map;
import org.geotools.api.filter.FilterFactory;
import org.geotools.api.filter.expression.Expression;
import org.geotools.data.memory.MemoryDataStore;
import org.geotools.data.simple.SimpleFeatureCollection;
import org.geotools.factory.CommonFactoryFinder;
import org.geotools.feature.NameImpl;
import org.geotools.feature.simple.SimpleFeatureTypeBuilder;
import org.geotools.process.Process;
import org.geotools.process.ProcessException;
import org.geotools.process.Processors;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Polygon;

/** A bad parameter fails the call with a ProcessException that names it and says what is expected. */
class BadParameterTest {
    private static SimpleFeatureCollection data;
    private final MorphProcess bean = new MorphProcess();

    @BeforeAll
    static void layer() throws Exception {
        MemoryDataStore store = NlsLayer.store();
        data = store.getFeatureSource(NlsLayer.TYPE).getFeatures();
    }

    private static Map<String, Object> good() {
        Map<String, Object> in = new HashMap<>();
        in.put("data", data);
        in.put("generalizedGeometry", "geom_50k");
        in.put("scaleDenominator", 30_000);
        in.put("detailedScale", 10_000);
        in.put("generalizedScale", 50_000);
        return in;
    }

    /** Runs through the Process API, as WPS does (GeoTools converts and checks multiplicity first). */
    private static void run(Map<String, Object> in) {
        Process p = Processors.createProcess(new NameImpl("tafbm", "Morph"));
        p.execute(in, null);
    }

    private static void assertProcessException(Map<String, Object> in, String... fragments) {
        assertThatThrownBy(() -> run(in)).isInstanceOf(ProcessException.class).message().contains(fragments);
    }

    @Test
    void goodParametersRun() {
        Map<String, Object> out = Processors.createProcess(new NameImpl("tafbm", "Morph")).execute(good(), null);
        assertThat(((SimpleFeatureCollection) out.get("result")).size()).isEqualTo(NlsLayer.pairs().size());
    }

    @Test
    void missingDetailedScale() {
        Map<String, Object> in = good();
        in.remove("detailedScale");
        // GeoTools' own multiplicity check (AnnotationDrivenProcessFactory.buildProcessArguments)
        assertProcessException(in, "detailedScale", "missing");
        // called directly, the bean says what the value means
        assertThatThrownBy(() -> bean.execute(data, "geom_50k", null, "30000", null, 50_000.0, null, null, null))
                .isInstanceOf(ProcessException.class)
                .hasMessage("tafbm:Morph: parameter detailedScale is required (T_a, the detailed scale "
                        + "denominator, e.g. 10000)");
    }

    @Test
    void detailedScaleNotBelowGeneralizedScale() {
        Map<String, Object> in = good();
        in.put("detailedScale", 50_000);
        in.put("generalizedScale", 10_000);
        assertProcessException(in, "detailedScale and generalizedScale", "must be smaller");
        in.put("generalizedScale", 50_000);
        assertProcessException(in, "must be smaller");
        in.put("detailedScale", -5);
        assertProcessException(in, "T_a", "positive");
    }

    @Test
    void unknownMapping() {
        Map<String, Object> in = good();
        in.put("mapping", "cubic");
        assertProcessException(in, "parameter mapping", "'linear'", "'log'", "'cubic'");
    }

    @Test
    void nonNumericOrMissingScale() {
        Map<String, Object> in = good();
        in.put("scaleDenominator", "1:25000");
        assertProcessException(in, "parameter scaleDenominator", "number or a numeric string", "'1:25000'");
        in.put("scaleDenominator", "-3");
        assertProcessException(in, "scaleDenominator", "positive");
        in.put("scaleDenominator", "NaN");
        assertProcessException(in, "scaleDenominator", "positive");
        in.remove("scaleDenominator");
        assertProcessException(in, "scaleDenominator");
        assertThatThrownBy(() -> bean.execute(data, "geom_50k", null, null, 10_000.0, 50_000.0, null, null, null))
                .isInstanceOf(ProcessException.class).hasMessageContaining("env('wms_scale_denominator')");
    }

    @Test
    void numericStringsAndNumbersOfAnyTypeAreScales() {
        for (Object s : new Object[] {"30000", " 30000.0 ", 30_000, 30_000L, 30_000.0f, new java.math.BigDecimal("3E4")}) {
            Map<String, Object> in = good();
            in.put("scaleDenominator", s);
            run(in);
        }
    }

    @Test
    void optionsOutOfRange() {
        Map<String, Object> in = good();
        in.put("angleTolerance", 95);
        assertProcessException(in, "parameter angleTolerance", "[0, 90)");
        in = good();
        in.put("matchRadius", -1);
        assertProcessException(in, "parameter matchRadius", "positive");
    }

    @Test
    void missingGeneralizedGeometry() {
        assertThatThrownBy(() -> bean.execute(data, " ", null, "30000", 10_000.0, 50_000.0, null, null, null))
                .isInstanceOf(ProcessException.class).hasMessageContaining("parameter generalizedGeometry is required");
        assertThatThrownBy(() -> bean.invertQuery(null, null, new org.geotools.api.data.Query("x"), null))
                .isInstanceOf(ProcessException.class).hasMessageContaining("generalizedGeometry");
    }

    @Test
    void geometriesInDifferentCrs() {
        SimpleFeatureTypeBuilder tb = new SimpleFeatureTypeBuilder();
        tb.setName("mixed");
        tb.add("geom", Polygon.class, NlsLayer.epsg("EPSG:3067", false));
        tb.add("geom_50k", Polygon.class, NlsLayer.epsg("EPSG:4326", true));
        MemoryDataStore store = new MemoryDataStore(tb.buildFeatureType());
        assertThatThrownBy(() -> bean.execute(store.getFeatureSource("mixed").getFeatures(), "geom_50k", null,
                "30000", 10_000.0, 50_000.0, null, null, null)).isInstanceOf(ProcessException.class)
                .hasMessageContaining("different CRSs").hasMessageContaining("EPSG:3067");
    }

    @Test
    void aNonNumericScaleLiteralInAnSldIsRefusedByGeoToolsNamingTheParameter() {
        // ProcessFunction.evaluateInputs converts each SLD parameter to the declared type (Double) before the
        // process runs, so this one never reaches MorphProcess: GeoTools' own message names the parameter
        FilterFactory ff = CommonFactoryFinder.getFilterFactory(null);
        Expression f = ff.function("tafbm:Morph", new Expression[] {
            ff.function("parameter", ff.literal("data")),
            ff.function("parameter", ff.literal("generalizedGeometry"), ff.literal("geom_50k")),
            ff.function("parameter", ff.literal("scaleDenominator"), ff.literal("30000")),
            ff.function("parameter", ff.literal("detailedScale"), ff.literal("ten thousand")),
            ff.function("parameter", ff.literal("generalizedScale"), ff.literal("50000"))});
        assertThatThrownBy(() -> f.evaluate(data)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("ten thousand").hasMessageContaining("for parameter detailedScale");
    }

    @Test
    void throughTheSldFunctionTheProcessExceptionIsTheCause() {
        // ProcessFunction.evaluate wraps a ProcessException in a RuntimeException ("Failed to evaluate the
        // process function, error is: ..."), which the renderer logs for the layer
        FilterFactory ff = CommonFactoryFinder.getFilterFactory(null);
        Expression f = ff.function("tafbm:Morph", new Expression[] {
            ff.function("parameter", ff.literal("data")),
            ff.function("parameter", ff.literal("generalizedGeometry"), ff.literal("geom_50k")),
            ff.function("parameter", ff.literal("scaleDenominator"), ff.literal("30000")),
            ff.function("parameter", ff.literal("detailedScale"), ff.literal("10000")),
            ff.function("parameter", ff.literal("generalizedScale"), ff.literal("50000")),
            ff.function("parameter", ff.literal("mapping"), ff.literal("cubic"))});
        assertThatThrownBy(() -> f.evaluate(data)).isInstanceOf(RuntimeException.class)
                .hasMessageContaining("parameter mapping must be 'linear' (eq. 14) or 'log', not 'cubic'")
                .hasCauseInstanceOf(ProcessException.class);
    }
}
