/**
 * The {@code tafbm} command line ({@link org.tafbm.cli.TafbmCli}): {@code morph}, {@code tfd}, {@code eval},
 * {@code render} and {@code demo}. An application, not an API: the commands, their options and output formats
 * are the promise (see README-cli.md), the classes are not.
 */
package org.tafbm.cli;
