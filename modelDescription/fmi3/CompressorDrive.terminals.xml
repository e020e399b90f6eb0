<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="shaft" matchingRule="plug" terminalKind="compressor-suspension.shaft" description="The crank shaft: the crank speed and its rate out (to the compressor)">
      <TerminalMemberVariable variableName="crank.speed" memberName="speed" variableKind="signal"/>
      <TerminalMemberVariable variableName="crank.speedRate" memberName="speedRate" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
