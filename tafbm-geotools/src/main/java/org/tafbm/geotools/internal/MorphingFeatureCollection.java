package org.tafbm.geotools.internal;

import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.NoSuchElementException;
import org.geotools.api.feature.FeatureVisitor;
import org.geotools.api.feature.simple.SimpleFeature;
import org.geotools.api.filter.Filter;
import org.geotools.api.filter.sort.SortBy;
import org.geotools.data.DataUtilities;
import org.geotools.data.simple.SimpleFeatureCollection;
import org.geotools.data.simple.SimpleFeatureIterator;
import org.geotools.feature.collection.DecoratingSimpleFeatureCollection;
import org.geotools.feature.collection.FilteringSimpleFeatureCollection;
import org.geotools.feature.simple.SimpleFeatureBuilder;
import org.geotools.geometry.jts.ReferencedEnvelope;

/**
 * The output of {@code tafbm:Morph}: the input collection, streamed, each feature rebuilt with the same feature
 * type, id, attributes and user data and its default geometry replaced by {@link FeatureMorpher}'s result.
 * Nothing is computed until a feature is read, as with gt-process-feature's {@code SimplifyProcess}, which
 * decorates its input the same way.
 *
 * <p>Everything that reads features goes through the morph: bounds, visitors, {@code toArray},
 * {@code subCollection} (the filter sees morphed geometries) and {@code sort} (sorting the input, then morphing).
 * {@code size()} is the input's, since every input feature is passed on. Not API.
 */
public final class MorphingFeatureCollection extends DecoratingSimpleFeatureCollection {
    private final FeatureMorpher morpher;

    public MorphingFeatureCollection(SimpleFeatureCollection delegate, FeatureMorpher morpher) {
        super(delegate);
        this.morpher = morpher;
    }

    @Override
    public SimpleFeatureIterator features() {
        return new MorphingIterator(delegate.features(), morpher);
    }

    @Override
    protected boolean canDelegate(FeatureVisitor visitor) {
        return false; // a visitor must see the morphed geometries, so it walks features()
    }

    @Override
    public ReferencedEnvelope getBounds() {
        return DataUtilities.bounds(this);
    }

    @Override
    public SimpleFeatureCollection subCollection(Filter filter) {
        if (filter == Filter.INCLUDE) {
            return this;
        }
        return new FilteringSimpleFeatureCollection(this, filter);
    }

    @Override
    public SimpleFeatureCollection sort(SortBy order) {
        return new MorphingFeatureCollection(delegate.sort(order), morpher);
    }

    @Override
    public Object[] toArray() {
        return list().toArray();
    }

    @Override
    public <F> F[] toArray(F[] array) {
        return list().toArray(array);
    }

    @Override
    public boolean contains(Object o) {
        return list().contains(o);
    }

    @Override
    public boolean containsAll(Collection<?> c) {
        return list().containsAll(c);
    }

    private List<SimpleFeature> list() {
        List<SimpleFeature> out = new ArrayList<>();
        try (SimpleFeatureIterator it = features()) {
            while (it.hasNext()) {
                out.add(it.next());
            }
        }
        return out;
    }

    /** One feature in, one feature out; not thread-safe (one per reader). */
    static final class MorphingIterator implements SimpleFeatureIterator {
        private final SimpleFeatureIterator delegate;
        private final FeatureMorpher.Session session;
        private final SimpleFeatureBuilder builder;
        private final String geometryName;

        MorphingIterator(SimpleFeatureIterator delegate, FeatureMorpher morpher) {
            this.delegate = delegate;
            this.session = morpher.session();
            this.builder = new SimpleFeatureBuilder(morpher.schema());
            this.geometryName = morpher.schema().getGeometryDescriptor().getLocalName();
        }

        @Override
        public boolean hasNext() {
            return delegate.hasNext();
        }

        @Override
        public SimpleFeature next() throws NoSuchElementException {
            SimpleFeature f = delegate.next();
            builder.init(f);
            builder.set(geometryName, session.morph(f));
            SimpleFeature out = builder.buildFeature(f.getID());
            if (f.hasUserData()) {
                out.getUserData().putAll(f.getUserData());
            }
            return out;
        }

        @Override
        public void close() {
            delegate.close();
        }
    }
}
