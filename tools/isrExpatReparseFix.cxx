/**
 * @brief   Turns off Expat's reparse deferral for VTK's XML readers.
 *
 * Debian 12's libexpat (2.5.0 with the CVE-2023-52425 fix backported) defers parsing of large
 * tokens. VTK 9.2's vtkXMLDataParser feeds the parser in blocks and stops at the `_` that opens
 * raw appended data; with deferral the `<AppendedData>` start tag has not been reported yet, so
 * `.vtp`/`.vtu` files above a few KB fail with "not well-formed (invalid token)". (VTK later
 * calls XML_SetReparseDeferralEnabled itself; 9.2 does not.)
 *
 * This library defines XML_ParserCreate, forwards to the real one and disables deferral. Linked
 * before VTK into `isr` (the one executable that reads VTK XML files), its definition wins
 * symbol lookup for VTK's calls; ParaView can preload it (README, "ParaView's own .vtp
 * readers"). It turns a security mitigation off for every parser of the process: docs/security.md
 * weighs that. testing/TestExpatFix.cxx checks that the fix is needed exactly when Expat defers.
 */
#include <dlfcn.h>

extern "C"
{
  typedef struct XML_ParserStruct* XML_Parser;

  __attribute__((visibility("default"))) XML_Parser XML_ParserCreate(const char* encoding)
  {
    using CreateFunction = XML_Parser (*)(const char*);
    using DeferralFunction = unsigned char (*)(XML_Parser, unsigned char);
    static const CreateFunction create =
      reinterpret_cast<CreateFunction>(dlsym(RTLD_NEXT, "XML_ParserCreate"));
    // Absent from Expat builds older than the fix: then there is no deferral to turn off.
    static const DeferralFunction setDeferral =
      reinterpret_cast<DeferralFunction>(dlsym(RTLD_NEXT, "XML_SetReparseDeferralEnabled"));
    if (!create)
    {
      return nullptr;
    }
    XML_Parser parser = create(encoding);
    if (parser && setDeferral)
    {
      setDeferral(parser, 0);
    }
    return parser;
  }
}
