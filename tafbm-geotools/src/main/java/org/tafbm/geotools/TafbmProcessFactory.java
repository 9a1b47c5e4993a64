package org.tafbm.geotools;

import org.geotools.process.factory.AnnotatedBeanProcessFactory;
import org.geotools.util.SimpleInternationalString;

/**
 * The process factory of the {@code tafbm} namespace, found through
 * {@code META-INF/services/org.geotools.process.ProcessFactory} as gt-process-feature's
 * {@code VectorProcessFactory} is for {@code vec}. {@link AnnotatedBeanProcessFactory} names each bean class by
 * its simple name without the {@code Process} suffix, so {@link MorphProcess} is {@code tafbm:Morph}; it wraps a
 * bean that has an {@code invertQuery} method as a {@code RenderingProcess}, which
 * {@code ProcessFunctionFactory} turns into a {@code RenderingTransformation} when an SLD calls it.
 */
public class TafbmProcessFactory extends AnnotatedBeanProcessFactory {
    /** The namespace prefix of the processes: {@value}. */
    public static final String NAMESPACE = "tafbm";

    public TafbmProcessFactory() {
        super(new SimpleInternationalString("TAFBM building footprint morphing"), NAMESPACE, MorphProcess.class);
    }
}
