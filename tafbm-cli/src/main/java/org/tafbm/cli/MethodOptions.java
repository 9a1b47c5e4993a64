package org.tafbm.cli;

import java.io.PrintWriter;
import org.tafbm.frame.LocalOriginStrategy;
import org.tafbm.morph.MorphStrategy;
import org.tafbm.morph.TafbmOptions;
import picocli.CommandLine.Option;

/** {@code --method} and TAFBM's two tolerances; a picocli mixin. */
final class MethodOptions {

    @Option(names = "--method", order = 15, paramLabel = "NAME", defaultValue = "tafbm",
            completionCandidates = Methods.Names.class,
            description = "Morph method: ${COMPLETION-CANDIDATES} (default: ${DEFAULT-VALUE}).")
    String method;

    @Option(names = "--angle-tolerance", order = 16, paramLabel = "DEGREES",
            description = "TAFBM's delta: sides of a and b whose directions differ by less are homogeneous"
                    + " (default: " + TafbmOptions.DEFAULT_ANGLE_TOLERANCE + ").")
    Double angleTolerance;

    @Option(names = "--match-radius", order = 17, paramLabel = "R",
            description = "TAFBM's r in map units (metres for geographic data, which is morphed in a local metric"
                    + " frame); default: " + TafbmOptions.DEFAULT_RELATIVE_RADIUS + " x sqrt(area of b).")
    Double matchRadius;

    /**
     * The strategy, with a note on {@code err} when tolerances were given to a method that ignores them.
     *
     * @throws CliException (exit 2) for an unknown method or a bad tolerance
     */
    MorphStrategy strategy(PrintWriter err, String command) {
        TafbmOptions options = TafbmOptions.defaults();
        try {
            if (angleTolerance != null) {
                options = options.withAngleTolerance(angleTolerance);
            }
            if (matchRadius != null) {
                options = options.withMatchRadius(matchRadius);
            }
        } catch (IllegalArgumentException e) {
            throw new CliException(e.getMessage(), 2);
        }
        if ((angleTolerance != null || matchRadius != null) && !Methods.usesTafbmOptions(method)) {
            err.println("tafbm " + command + ": note: --angle-tolerance and --match-radius apply to tafbm only; "
                    + "method " + method + " ignores them");
        }
        // planar data of any magnitude: far-out footprints about a local origin, oversized ones refused
        return LocalOriginStrategy.of(Methods.create(method, options), matchRadius == null);
    }
}
