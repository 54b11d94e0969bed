# make install PREFIX=/usr/local DESTDIR= : headers, libraries, pkg-config
# file, CMake package config and the programs.
VERSION ?= 0.1.0
INSTALL_PROGRAMS = $(filter $(BUILD)/bin/imoabc-%,$(PROGRAMS))
.PHONY: install uninstall
install: lib programs
	install -d $(DESTDIR)$(PREFIX)/include/imoabc $(DESTDIR)$(PREFIX)/lib/pkgconfig \
	    $(DESTDIR)$(PREFIX)/lib/cmake/imoabc $(DESTDIR)$(PREFIX)/bin
	install -m 644 $(filter-out include/imoabc/config.h,$(wildcard include/imoabc/*.h)) \
	    $(DESTDIR)$(PREFIX)/include/imoabc/
	tools/freeze-config.sh "$(CC) $(CPPFLAGS) $(CFLAGS)" include/imoabc/config.h \
	    $(DESTDIR)$(PREFIX)/include/imoabc/config.h
	chmod 644 $(DESTDIR)$(PREFIX)/include/imoabc/config.h
	install -m 644 $(LIB) $(DESTDIR)$(PREFIX)/lib/
	install -m 644 $(BUILD)/libimoabc-render.a $(DESTDIR)$(PREFIX)/lib/
	install -m 644 $(BUILD)/libimoabc-collision.a $(DESTDIR)$(PREFIX)/lib/
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@VERSION@|$(VERSION)|' packaging/imoabc.pc.in \
	    > $(DESTDIR)$(PREFIX)/lib/pkgconfig/imoabc.pc
	sed -e 's|@VERSION@|$(VERSION)|' packaging/imoabcConfig.cmake.in \
	    > $(DESTDIR)$(PREFIX)/lib/cmake/imoabc/imoabcConfig.cmake
	sed -e 's|@VERSION@|$(VERSION)|' packaging/imoabcConfigVersion.cmake.in \
	    > $(DESTDIR)$(PREFIX)/lib/cmake/imoabc/imoabcConfigVersion.cmake
	install -m 755 $(INSTALL_PROGRAMS) $(DESTDIR)$(PREFIX)/bin/
	if [ -f $(BUILD)/imoabc-types.jar ]; then \
	    install -d $(DESTDIR)$(PREFIX)/share/java && \
	    install -m 644 $(BUILD)/imoabc-types.jar $(DESTDIR)$(PREFIX)/share/java/; fi

uninstall:
	rm -rf $(DESTDIR)$(PREFIX)/include/imoabc $(DESTDIR)$(PREFIX)/lib/cmake/imoabc
	rm -f $(DESTDIR)$(PREFIX)/lib/libimoabc.a $(DESTDIR)$(PREFIX)/lib/libimoabc-render.a \
	    $(DESTDIR)$(PREFIX)/lib/libimoabc-collision.a \
	    $(DESTDIR)$(PREFIX)/lib/pkgconfig/imoabc.pc
	for p in $(notdir $(INSTALL_PROGRAMS)); do rm -f $(DESTDIR)$(PREFIX)/bin/$$p; done
	rm -f $(DESTDIR)$(PREFIX)/share/java/imoabc-types.jar
