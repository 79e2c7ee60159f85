# mk/package.mk - nadir as a package: install, uninstall, the optional
# shared library, the LCM types for Python and C++, the Python example.
#
#   make install         every program, the library, headers, nadir.pc, the
#                        CMake package (find_package(nadir)), man pages,
#                        docs, the DBC, lcmtypes, Java/Python/C++ LCM types;
#                        PREFIX=/usr/local DESTDIR= (tools/install.sh)
#   make install SHARED=1  also libnadir.so (make SHARED=1 builds it)
#   make uninstall       removes exactly what install put (same variables)
#   make python-example  reads $(B)/run/sil.lcm into pandas (examples/
#                        read_log.py, in a venv under $(B)/py; LOG=...)
#   make man             rewrites man/*.1 from the programs' --help

NADIR_VERSION := $(shell sed -n 's/^\#define NADIR_VERSION_STRING "\(.*\)"$$/\1/p' include/nadir/version.h)
NADIR_MAJOR := $(firstword $(subst ., ,$(NADIR_VERSION)))
SHARED ?=
BINDIR ?= $(PREFIX)/bin
LIBDIR ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
DATADIR ?= $(PREFIX)/share
MANDIR ?= $(DATADIR)/man
DOCDIR ?= $(DATADIR)/doc/nadir
JAVADIR ?= $(DATADIR)/java
PYTHONDIR ?= $(PREFIX)/lib/python3/dist-packages
# Debian's Python (numpy, pandas from apt), not one earlier on PATH
PY_BASE ?= $(firstword $(wildcard /usr/bin/python3) python3)

# --- the shared library: the core again, position-independent ------------
PIC_OBJ := $(CORE_SRC:src/core/%.c=$(B)/obj/pic/core/%.o)
NADIR_SO := $(B)/libnadir.so.$(NADIR_VERSION)
$(B)/obj/pic/core/%.o: src/core/%.c | $(B)/obj/pic/core
	$(CC) $(NADIR_CFLAGS) -fPIC -c $< -o $@
$(NADIR_SO): $(PIC_OBJ)
	$(CC) -shared -Wl,-soname,libnadir.so.$(NADIR_MAJOR) $(LDFLAGS) $^ -lm -o $@
$(B)/libnadir.so: $(NADIR_SO)
	ln -sf $(notdir $<) $@
$(B)/obj/pic/core $(B)/install:
	mkdir -p $@
ifeq ($(SHARED),1)
ALL_EXTRA += $(B)/libnadir.so
endif

# --- LCM types for Python and C++ (lcm-gen -p, -x) ------------------------
LCMGEN_PY_STAMP := $(B)/lcmgen/python.stamp
LCMGEN_CPP_STAMP := $(B)/lcmgen/cpp.stamp
$(LCMGEN_PY_STAMP): $(LCM_TYPES)
	rm -rf $(B)/lcmgen/python
	mkdir -p $(B)/lcmgen/python
	lcm-gen -p --ppath $(B)/lcmgen/python $(LCM_TYPES)
	touch $@
$(LCMGEN_CPP_STAMP): $(LCM_TYPES)
	rm -rf $(B)/lcmgen/cpp
	mkdir -p $(B)/lcmgen/cpp
	lcm-gen -x --cpp-hpath $(B)/lcmgen/cpp $(LCM_TYPES)
	touch $@
ifeq ($(LCM_HAVE),yes)
ALL_EXTRA += $(LCMGEN_PY_STAMP) $(LCMGEN_CPP_STAMP)
endif

# --- install, uninstall ----------------------------------------------------
$(B)/install/nadir.pc: tools/nadir.pc.in include/nadir/version.h | $(B)/install
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(LIBDIR)|' \
	    -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|' -e 's|@VERSION@|$(NADIR_VERSION)|' $< >$@
# the config finds the prefix from its own place: LIBDIR/cmake/nadir up to
# PREFIX (LIBDIR and INCLUDEDIR must lie under PREFIX)
CMAKE_LIB_REL := $(patsubst $(PREFIX)/%,%,$(LIBDIR))
CMAKE_INC_REL := $(patsubst $(PREFIX)/%,%,$(INCLUDEDIR))
pkg_space := $(subst ,, )
CMAKE_UP := $(subst $(pkg_space),/,$(foreach d,$(subst /, ,$(CMAKE_LIB_REL)) cmake nadir,..))
$(B)/install/nadirConfig.cmake: tools/nadirConfig.cmake.in include/nadir/version.h | $(B)/install
	sed -e 's|@CMAKE_UP@|$(CMAKE_UP)|' -e 's|@LIB_REL@|$(CMAKE_LIB_REL)|' \
	    -e 's|@INCLUDE_REL@|$(CMAKE_INC_REL)|' -e 's|@VERSION@|$(NADIR_VERSION)|' \
	    -e 's|@MAJOR@|$(NADIR_MAJOR)|' $< >$@
$(B)/install/nadirConfigVersion.cmake: tools/nadirConfigVersion.cmake.in include/nadir/version.h | $(B)/install
	sed -e 's|@VERSION@|$(NADIR_VERSION)|' -e 's|@MAJOR@|$(NADIR_MAJOR)|' $< >$@

INSTALL_ENV = B='$(B)' PREFIX='$(PREFIX)' DESTDIR='$(DESTDIR)' BINDIR='$(BINDIR)' \
    LIBDIR='$(LIBDIR)' INCLUDEDIR='$(INCLUDEDIR)' DATADIR='$(DATADIR)' MANDIR='$(MANDIR)' \
    DOCDIR='$(DOCDIR)' JAVADIR='$(JAVADIR)' PYTHONDIR='$(PYTHONDIR)' \
    VERSION='$(NADIR_VERSION)' LCM='$(LCM_HAVE)' SHARED='$(SHARED)'
.PHONY: uninstall install-list python-example man
# nadir.pc carries PREFIX: made again at every install
install: all $(if $(filter 1,$(SHARED)),$(B)/libnadir.so) $(B)/install/nadirConfig.cmake \
         $(B)/install/nadirConfigVersion.cmake
	@$(MAKE) --no-print-directory -B $(B)/install/nadir.pc $(B)/install/nadirConfig.cmake
	$(INSTALL_ENV) sh tools/install.sh install
	@echo "installed nadir $(NADIR_VERSION) under $(DESTDIR)$(PREFIX)"
uninstall:
	$(INSTALL_ENV) sh tools/install.sh uninstall
install-list:
	@$(INSTALL_ENV) sh tools/install.sh list

# --- Python: the lcm module in a venv, the example -------------------------
PY_VENV := $(B)/py
PY_REQ := tools/python-requirements.txt
$(PY_VENV)/stamp: $(PY_REQ)
	rm -rf $(PY_VENV)
	$(PY_BASE) -m venv --system-site-packages $(PY_VENV)
	$(PY_VENV)/bin/python -m pip install -q --disable-pip-version-check -r $(PY_REQ)
	touch $@
LOG ?= $(B)/run/sil.lcm
python-example: $(PY_VENV)/stamp $(LCMGEN_PY_STAMP)
	@test -f '$(LOG)' || { echo "no $(LOG): make run first (or LOG=PATH)"; exit 2; }
	PYTHONPATH=$(B)/lcmgen/python $(PY_VENV)/bin/python examples/read_log.py '$(LOG)'

man: all
	for p in $(notdir $(filter-out %.d,$(wildcard $(B)/bin/nadir*))); do \
	    sh tools/mkman.sh $(B)/bin/$$p >man/$$p.1 || exit 1; done

DEPS_SETS += package
